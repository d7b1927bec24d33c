// Body genes in the genome: after the controller's parameters, in the declaration's features order,
// each in its own range with the config's bits, the controller's encoding unchanged.
#include <gtest/gtest.h>

#include "evodyn/base/error.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "support/body_gene_configs.hpp"

namespace evodyn {
namespace {

TEST(BodyGenesEncoding, GenesFollowTheControllerWithTheirOwnRanges) {
  Config config = testing::walker_with_body_genes();
  config.set("encoding.bits_per_parameter", std::int64_t{6});
  const auto specs = find_task_kind(testing::test_tasks(), "walker").parameters(config);
  const Encoding genes = make_encoding(config, specs);
  const Encoding plain = make_encoding(testing::defaults("walker"), find_task_kind(testing::test_tasks(), "walker")
                                                                         .parameters(testing::defaults("walker")));
  ASSERT_EQ(genes.param_count(), 53u);
  EXPECT_EQ(genes.bit_count(), 53u * 6u);
  for (std::size_t p = 0; p < 50; ++p) {
    EXPECT_EQ(genes.params()[p].name, plain.params()[p].name);
    EXPECT_EQ(genes.intervals()[p], plain.intervals()[p]) << genes.params()[p].name;
  }
  const std::vector<std::string> names{"body.leg_length", "body.hip_spacing", "body.hip_range"};
  const std::vector<Interval> ranges{{10.0, 20.0}, {8.0, 16.0}, {0.3, 0.7}};
  for (std::size_t g = 0; g < 3; ++g) {
    EXPECT_EQ(genes.params()[50 + g].name, names[g]);
    EXPECT_EQ(genes.params()[50 + g].kind, ParamKind::BodyFeature);
    EXPECT_EQ(genes.intervals()[50 + g], ranges[g]);
  }
  // A gene decodes on the grid as any parameter: level 0 is lo, level 2^n - 1 just under hi.
  Bits bits(genes.bit_count(), 0);
  genes.set_level(bits, 51, 63);
  const auto values = genes.decode(bits);
  EXPECT_EQ(values[50], 10.0);
  EXPECT_EQ(values[51], 8.0 + 8.0 * 63.0 / 64.0);
}

TEST(BodyGenesEncoding, TheLegTaskCarriesItsGenesAfterItsController) {
  const auto specs = find_task_kind(testing::test_tasks(), "leg").parameters(testing::config_from_toml(
      "[task]\nname = \"leg\"\n[body.genes]\nfoot_mass = [0.5, 1.0]\n", "leg.toml"));
  ASSERT_EQ(specs.size(), 41u);
  EXPECT_EQ(specs.back().name, "body.foot_mass");
  EXPECT_EQ(specs.back().range, (Interval{0.5, 1.0}));
}

TEST(BodyGenesEncoding, ABodyFeatureWithoutItsOwnRangeIsRefused) {
  EXPECT_THROW(Encoding({{"body.x", ParamKind::BodyFeature}}, 4, KindRanges{}, Grid::GAucsd), Error);
}

}  // namespace
}  // namespace evodyn

// The body-gene declaration of an experiment's config: [body.genes] feature = [lo, hi], read in the
// features' order, checked with one line naming the file and the key, and saved only when given.
#include <gtest/gtest.h>

#include "evodyn/base/error.hpp"
#include "evodyn/body/body_genes.hpp"
#include "evodyn/body/insect_features.hpp"
#include "evodyn/config/config_toml.hpp"
#include "support/body_gene_configs.hpp"

namespace evodyn {
namespace {

std::string error_of(const std::string& genes) {
  try {
    BodyGenes::from_config(testing::config_from_toml("[task]\nname = \"walker\"\n[body.genes]\n" + genes, "x.toml"),
                           insect_feature_table());
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(BodyGenesConfig, ReadsTheDeclaredRangesInTheFeaturesOrder) {
  const BodyGenes genes = BodyGenes::from_config(testing::walker_with_body_genes(), insect_feature_table());
  ASSERT_EQ(genes.size(), 3u);
  // The file names hip_range first; the genome's order is the features' (leg length, spacing, range).
  EXPECT_EQ(genes.genes()[0].key(), "body.genes.leg_length");
  EXPECT_EQ(genes.genes()[1].key(), "body.genes.hip_spacing");
  EXPECT_EQ(genes.genes()[2].key(), "body.genes.hip_range");
  EXPECT_EQ(genes.genes()[0].range, (Interval{10.0, 20.0}));
  EXPECT_EQ(genes.genes()[2].range, (Interval{0.3, 0.7}));
  const InsectVariation variation = insect_variation(genes, std::vector<double>{12.5, 9.0, 0.5});
  EXPECT_EQ(variation.leg_length, 12.5);
  EXPECT_EQ(variation.hip_spacing, 9.0);
  EXPECT_EQ(variation.hip_range, 0.5);
  EXPECT_FALSE(variation.foot_mass);
}

TEST(BodyGenesConfig, BadDeclarationsAreOneLineNamingTheFileAndTheKey) {
  EXPECT_EQ(error_of("tail_length = [1.0, 2.0]"), "x.toml: body.genes.tail_length: unknown key (evodyn info --keys lists them)");
  EXPECT_EQ(error_of("leg_length = [20.0, 10.0]"),
            "x.toml: body.genes.leg_length: must be [lo, hi] with lo < hi (or [] for no gene)");
  EXPECT_EQ(error_of("leg_length = [10.0]"), "x.toml: body.genes.leg_length: must be [lo, hi] with lo < hi (or [] for no gene)");
  EXPECT_EQ(error_of("foot_mass = [-1.0, 2.0]"), "x.toml: body.genes.foot_mass: must be a positive number, got -1");
  EXPECT_EQ(error_of("hip_range = [0.3, 2.0]"),
            "x.toml: body.genes.hip_range: the hip limit must be at most pi/2 radians, got 2");
  EXPECT_EQ(error_of("leg_length = \"long\""), "x.toml: body.genes.leg_length: must be a list of numbers");
  EXPECT_EQ(error_of("leg_length = [10.0, 20.0]\nleg_length_2 = [10.0, 20.0]"),
            "x.toml: body.genes.leg_length_2: conflicts with body.genes.leg_length (one gene for every leg, or one per "
            "segment)");
  EXPECT_EQ(error_of("velocity_decay = [0.0, 0.2]"), "no error") << "a decay may be zero";
}

TEST(BodyGenesConfig, AConfigWithoutGenesSavesAsBefore) {
  const Config plain = testing::defaults("walker");
  EXPECT_TRUE(BodyGenes::from_config(plain, insect_feature_table()).empty());
  const nlohmann::json saved = plain.to_json();
  for (const auto& [key, value] : saved.items()) EXPECT_NE(key.rfind("body.", 0), 0u) << key;
  EXPECT_EQ(config_to_toml(plain).find("[body]"), std::string::npos);
  EXPECT_NE(plain.schema().find("body.genes.leg_length"), nullptr) << "the keys exist, unset";
}

TEST(BodyGenesConfig, ADeclarationSurvivesTheSavedConfig) {
  const Config genes = testing::walker_with_body_genes();
  const Config from_toml = testing::config_from_toml(config_to_toml(genes), "config.toml");
  const Config from_json = testing::config_from_json(genes.to_json(), "best.json");
  for (const Config* saved : {&from_toml, &from_json}) {
    EXPECT_EQ(saved->get_list("body.genes.leg_length"), (std::vector<double>{10.0, 20.0}));
    EXPECT_EQ(saved->get_list("body.genes.hip_range"), (std::vector<double>{0.3, 0.7}));
    EXPECT_TRUE(saved->get_list("body.genes.foot_mass").empty());
  }
}

}  // namespace
}  // namespace evodyn

// A model with body genes checks them against its MJCF when it loads (a feature the template
// lacks, a range end that makes no body: one line naming the config and the key), and its
// fingerprint covers the declaration while a model without genes keeps the one it had.
#include <gtest/gtest.h>

#include "evodyn/base/error.hpp"
#include "evodyn/tasks/walker/task.hpp"
#include "support/body_gene_configs.hpp"

namespace evodyn {
namespace {

std::string load_error(const std::string& task, const std::string& genes) {
  try {
    const Config config =
        testing::config_from_toml("[task]\nname = \"" + task + "\"\n[body.genes]\n" + genes, "genes.toml");
    WalkerModel(config, task == "walker");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(BodyGenesModel, AGeneTheTemplateLacksIsOneLineNamingTheKey) {
  EXPECT_EQ(load_error("walker", "leg_length_4 = [10.0, 20.0]"),
            "genes.toml: body.genes.leg_length_4: insect.xml has 3 segments of legs");
  EXPECT_EQ(load_error("leg", "hip_spacing = [8.0, 16.0]"),
            "genes.toml: body.genes.hip_spacing: leg.xml has one segment of legs: no spacing between segments to evolve");
}

TEST(BodyGenesModel, ARangeEndThatMakesNoBodyIsOneLineNamingTheKey) {
  const std::string error = load_error("walker", "foot_mass = [1e-30, 1.0]");
  EXPECT_EQ(error.rfind("genes.toml: body.genes.foot_mass: the body at 1e-30 fails: insect.xml: ", 0), 0u) << error;
  EXPECT_NE(error.find("mjMINVAL"), std::string::npos) << error;
}

TEST(BodyGenesModel, PerSegmentGenesAndTheOneLeggedTemplateBuild) {
  const WalkerModel walker(testing::config_from_toml(
                               "[task]\nname = \"walker\"\n[body.genes]\nleg_length_1 = [10.0, 20.0]\n"
                               "leg_length_3 = [10.0, 20.0]\n",
                               "segments.toml"),
                           true);
  const auto body = walker.genome_bodies()->body(std::vector<double>{11.0, 17.0});
  for (const LegLayout& leg : body->layout.legs)
    EXPECT_DOUBLE_EQ(leg.length, leg.segment == 1 ? 11.0 : leg.segment == 3 ? 17.0 : 15.0) << leg.label;
  const WalkerModel leg(testing::config_from_toml(
                            "[task]\nname = \"leg\"\n[body.genes]\nleg_length = [10.0, 20.0]\n", "leg.toml"),
                        false);
  EXPECT_DOUBLE_EQ(leg.genome_bodies()->body(std::vector<double>{12.0})->layout.legs.at(0).length, 12.0);
}

TEST(BodyGenesModel, TheFingerprintCoversTheDeclaration) {
  const Config plain = testing::defaults("walker");
  Config declared = plain;
  declared.set("body.genes.leg_length", std::vector<double>{10.0, 20.0});
  Config wider = plain;
  wider.set("body.genes.leg_length", std::vector<double>{10.0, 25.0});
  Config other = plain;
  other.set("body.genes.hip_width", std::vector<double>{10.0, 20.0});
  const std::string p = WalkerModel(plain, true).fingerprint(), d = WalkerModel(declared, true).fingerprint();
  EXPECT_EQ(WalkerModel(declared, true).fingerprint(), d);
  EXPECT_NE(d, p);
  EXPECT_NE(WalkerModel(wider, true).fingerprint(), d);
  EXPECT_NE(WalkerModel(other, true).fingerprint(), d);
  EXPECT_TRUE(WalkerModel(plain, true).genome_bodies() == nullptr);
}

}  // namespace
}  // namespace evodyn

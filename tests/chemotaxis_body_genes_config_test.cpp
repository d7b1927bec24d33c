// The body genes of a chemotaxis experiment: [body.genes] sensor_angle and motor_offset, read in
// the features' order after the network's parameters, checked with one line naming the config
// file and the key (a feature the agent lacks, a bad range, a value no body can have, a gene the
// architecture or the MJCF cannot use), and covered by the fingerprint.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "evodyn/base/error.hpp"
#include "evodyn/base/number_format.hpp"
#include "evodyn/body/chemotaxis_features.hpp"
#include "evodyn/tasks/chemotaxis/task.hpp"
#include "support/body_gene_configs.hpp"

namespace evodyn {
namespace {

// The error of loading a chemotaxis model with these genes (and any other task keys), or "no error".
std::string load_error(const std::string& genes, const std::string& task_keys = "") {
  try {
    ChemotaxisModel(testing::config_from_toml(
        "[task]\nname = \"chemotaxis\"\n" + task_keys + "[body.genes]\n" + genes, "x.toml"));
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ChemotaxisBodyGenesConfig, GenesFollowTheNetworkInTheFeaturesOrder) {
  const Config config = testing::chemotaxis_with_body_genes();  // the file names motor_offset first
  const auto specs = chemotaxis_task_parameters(config);
  ASSERT_EQ(specs.size(), 26u);
  EXPECT_EQ(specs[24].name, "body.sensor_angle");
  EXPECT_EQ(specs[24].kind, ParamKind::BodyFeature);
  EXPECT_EQ(*specs[24].range, (Interval{0.1745, 1.5707963}));
  EXPECT_EQ(specs[25].name, "body.motor_offset");
  EXPECT_EQ(*specs[25].range, (Interval{1.0, 5.0}));
  const ChemotaxisModel model(config);
  EXPECT_EQ(model.parameters().size(), 26u);
  EXPECT_EQ(model.controller_parameter_count(), 24u);
  const BodyGenes& genes = model.genome_bodies()->genes();
  const ChemotaxisVariation v = chemotaxis_variation(genes, std::vector<double>{0.5, 2.0});
  EXPECT_EQ(v.sensor_angle, 0.5);
  EXPECT_EQ(v.motor_offset, 2.0);
  EXPECT_EQ(genes.describe(std::vector<double>{0.5, 2.0}), "sensor_angle 0.5, motor_offset 2");
  // The insect's genes are not the agent's, and the other way round.
  EXPECT_THROW(chemotaxis_variation(BodyGenes(), std::vector<double>{}), Error);
}

TEST(ChemotaxisBodyGenesConfig, OneGeneAloneIsOneParameter) {
  const ChemotaxisModel model(
      testing::config_from_toml("[task]\nname = \"chemotaxis\"\n[body.genes]\nmotor_offset = [1.0, 5.0]\n", "x.toml"));
  ASSERT_EQ(model.parameters().size(), 25u);
  EXPECT_EQ(model.parameters().back().name, "body.motor_offset");
}

TEST(ChemotaxisBodyGenesConfig, BadDeclarationsAreOneLineNamingTheFileAndTheKey) {
  EXPECT_EQ(load_error("hip_spacing = [8.0, 16.0]"),
            "x.toml: body.genes.hip_spacing: unknown key (evodyn info --keys lists them)")
      << "an insect's feature is not the agent's";
  EXPECT_EQ(load_error("sensor_angle = [1.0, 0.5]"),
            "x.toml: body.genes.sensor_angle: must be [lo, hi] with lo < hi (or [] for no gene)");
  EXPECT_EQ(load_error("motor_offset = [2.0]"),
            "x.toml: body.genes.motor_offset: must be [lo, hi] with lo < hi (or [] for no gene)");
  EXPECT_EQ(load_error("sensor_angle = [0.0, 1.0]"), "x.toml: body.genes.sensor_angle: must be a positive number, got 0");
  EXPECT_EQ(load_error("sensor_angle = [0.5, 1.6]"),
            "x.toml: body.genes.sensor_angle: the sensor angle must be at most pi/2 radians (1.5707963), got 1.6");
  EXPECT_EQ(load_error("motor_offset = [-1.0, 5.0]"), "x.toml: body.genes.motor_offset: must be a positive number, got -1");
  EXPECT_EQ(load_error("motor_offset = [1.0, 5.5]"),
            "x.toml: body.genes.motor_offset: must be at most the body radius of chemotaxis.xml (5), got 5.5");
  EXPECT_EQ(load_error("sensor_angle = [0.2, 1.0]", "architecture = \"single5\"\n"),
            "x.toml: body.genes.sensor_angle: the network senses at sensor_front only (task.architecture): no sensor "
            "angle to evolve");
  EXPECT_EQ(load_error("motor_offset = [1.0, 5.0]", "architecture = \"single5\"\n"), "no error")
      << "a single-sensor agent still turns by its motors";
  const double half_pi = std::numbers::pi / 2;
  EXPECT_EQ(load_error("sensor_angle = [0.1, " + std::to_string(half_pi) + "]"), "no error") << "pi/2 is allowed";
}

// The generator names the template and what it lacks.
TEST(ChemotaxisBodyGenesConfig, ATemplateWithoutTheSitesIsOneLineNamingIt) {
  auto error_of = [](const std::string& xml, const ChemotaxisVariation& v) {
    try {
      generate_chemotaxis_body(xml, "t.xml", v);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string agent = R"(<mujoco><worldbody><body name="agent"><geom name="body" type="cylinder" size="4 1"/>
      <site name="sensor_left" pos="1 1 1"/><site name="sensor_right" pos="1 -1 1"/></body></worldbody></mujoco>)";
  EXPECT_EQ(error_of(agent, {.motor_offset = 2.0}), "t.xml: no site named motor_left");
  EXPECT_EQ(error_of(agent, {.sensor_angle = 0.5}), "no error");
  // On the rim of the radius-4 body, not at the template site's distance (sqrt 2).
  const std::string moved = generate_chemotaxis_body(agent, "t.xml", {.sensor_angle = 0.5});
  const std::string left = format_shortest(4 * std::cos(0.5)) + " " + format_shortest(4 * std::sin(0.5)) + " 1";
  EXPECT_NE(moved.find("<site name=\"sensor_left\" pos=\"" + left + "\""), std::string::npos) << moved;
  EXPECT_EQ(error_of("<mujoco><worldbody><site name=\"sensor_left\" pos=\"1 1 1\"/></worldbody></mujoco>", {.sensor_angle = 0.5}),
            "t.xml: no geom named body (the agent, whose radius puts the sensors on its rim)");
  EXPECT_EQ(error_of("<mujoco>", {}).rfind("t.xml: not valid XML: ", 0), 0u);
  EXPECT_EQ(error_of(agent, {.sensor_angle = 2.0}), "sensor_angle: the sensor angle must be at most pi/2 radians (1.5707963), got 2");
}

TEST(ChemotaxisBodyGenesConfig, TheFingerprintCoversTheDeclaration) {
  const Config plain = testing::defaults("chemotaxis");
  Config declared = plain;
  declared.set("body.genes.sensor_angle", std::vector<double>{0.2, 1.0});
  Config wider = plain;
  wider.set("body.genes.sensor_angle", std::vector<double>{0.2, 1.2});
  Config other = plain;
  other.set("body.genes.motor_offset", std::vector<double>{0.2, 1.0});
  const std::string d = ChemotaxisModel(declared).fingerprint();
  EXPECT_EQ(ChemotaxisModel(declared).fingerprint(), d);
  EXPECT_NE(ChemotaxisModel(plain).fingerprint(), d);
  EXPECT_NE(ChemotaxisModel(wider).fingerprint(), d);
  EXPECT_NE(ChemotaxisModel(other).fingerprint(), d);
  EXPECT_TRUE(ChemotaxisModel(plain).genome_bodies() == nullptr);
  EXPECT_EQ(ChemotaxisModel(plain).progress_note(), "") << "no bodies, no note";
}

TEST(ChemotaxisBodyGenesConfig, AConfigWithoutGenesSavesAsBefore) {
  const Config plain = testing::defaults("chemotaxis");
  const nlohmann::json saved_plain = plain.to_json();
  for (const auto& [key, value] : saved_plain.items()) EXPECT_NE(key.rfind("body.", 0), 0u) << key;
  EXPECT_EQ(ChemotaxisModel(plain).parameters().size(), 24u);
  const Config genes = testing::chemotaxis_with_body_genes();
  const Config saved = testing::config_from_json(genes.to_json(), "best.json");
  EXPECT_EQ(saved.get_list("body.genes.sensor_angle"), (std::vector<double>{0.1745, 1.5707963}));
  EXPECT_EQ(saved.get_list("body.genes.motor_offset"), (std::vector<double>{1.0, 5.0}));
}

}  // namespace
}  // namespace evodyn

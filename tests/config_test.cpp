#include "evodyn/config/config.hpp"

#include <gtest/gtest.h>

#include "evodyn/config/config_toml.hpp"
#include "evodyn/base/error.hpp"
#include "support/experiments.hpp"
#include "support/noisy_sphere_task.hpp"

namespace evodyn {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kBase = "[task]\nname = \"noisy_sphere\"\n";

TEST(Config, UnknownKeyIsAnErrorNamingFileAndKey) {
  const std::string message =
      error_of([] { evodyn::testing::config_from_toml(kBase + "[ga]\nmutation_rat = 0.1\n", "exp.toml"); });
  EXPECT_NE(message.find("exp.toml"), std::string::npos) << message;
  EXPECT_NE(message.find("ga.mutation_rat"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key"), std::string::npos) << message;
}

TEST(Config, WrongTypeAndOutOfRangeValuesAreErrorsNamingTheKey) {
  const std::string type = error_of([] { evodyn::testing::config_from_toml(kBase + "[ga]\npopulation_size = \"many\"\n", "e.toml"); });
  EXPECT_NE(type.find("ga.population_size: must be an integer"), std::string::npos) << type;
  const std::string range = error_of([] { evodyn::testing::config_from_toml(kBase + "[ga]\nmutation_rate = 1.5\n", "e.toml"); });
  EXPECT_NE(range.find("e.toml: ga.mutation_rate: must be in [0, 1]"), std::string::npos) << range;
  const std::string choice = error_of([] { evodyn::testing::config_from_toml(kBase + "[ga]\nmode = \"annealing\"\n", "e.toml"); });
  EXPECT_NE(choice.find("ga.mode"), std::string::npos) << choice;
}

TEST(Config, TomlSyntaxErrorNamesFileAndLine) {
  const std::string message = error_of([] { evodyn::testing::config_from_toml(kBase + "[ga]\nmutation_rate = = 2\n", "bad.toml"); });
  EXPECT_EQ(message.rfind("bad.toml:4:", 0), 0u) << message;
}

TEST(Config, SetParsesEveryValueType) {
  Config c = evodyn::testing::config_from_toml(kBase, "e.toml");
  c.set_from_string("ga.population_size=64");
  c.set_from_string("ga.mutation_rate=0.008");
  c.set_from_string("ga.dpe=false");
  c.set_from_string("ga.mode=mutation");  // bare string
  c.set_from_string("task.label=\"with = sign\"");
  c.set_from_string("encoding.weight_range=[-8, 8.5]");
  c.set_from_string("ga.sigma_scaling=3");  // an integer literal for a real key
  EXPECT_EQ(c.get_int("ga.population_size"), 64);
  EXPECT_DOUBLE_EQ(c.get_double("ga.mutation_rate"), 0.008);
  EXPECT_FALSE(c.get_bool("ga.dpe"));
  EXPECT_EQ(c.get_string("ga.mode"), "mutation");
  EXPECT_EQ(c.get_string("task.label"), "with = sign");
  EXPECT_EQ(c.get_list("encoding.weight_range"), (std::vector<double>{-8, 8.5}));
  EXPECT_DOUBLE_EQ(c.get_double("ga.sigma_scaling"), 3.0);

  EXPECT_NE(error_of([&] { c.set_from_string("ga.population_size=1.5"); }).find("not an integer"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set_from_string("ga.dpe=maybe"); }).find("ga.dpe"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set_from_string("ga.population_size"); }).find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set_from_string("ga.nope=1"); }).find("ga.nope: unknown key"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set_from_string("ga.population_size=1"); }).find("must be in"), std::string::npos);
  EXPECT_EQ(c.get_int("ga.population_size"), 64) << "a rejected --set must not change the value";
}

TEST(Config, WrittenTomlReadsBackToTheSameValues) {
  Config c = evodyn::testing::config_from_toml(kBase, "e.toml");
  c.set_from_string("task.label=\"quote \\\" backslash \\\\ tab\t\"");
  c.set_from_string("ga.mutation_rate=0.1");        // not exactly representable
  c.set_from_string("ga.sigma_scaling=2");          // integral real must stay real
  c.set_from_string("encoding.threshold_range=[-4, 1e-7]");
  const std::string toml = config_to_toml(c);
  const Config back = evodyn::testing::config_from_toml(toml, "written.toml");
  EXPECT_EQ(back.to_json(), c.to_json()) << toml;
}

}  // namespace
}  // namespace evodyn

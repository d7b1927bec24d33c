// The configs under configs/ are the experiments users copy, so each states every setting of its
// task outright, including those at their defaults: a reader sees what the run does without the
// schema, and a default changed later cannot silently change a shipped experiment.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "support/experiments.hpp"

namespace evodyn {
namespace {

std::vector<std::filesystem::path> shipped_configs() {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(EVODYN_SOURCE_DIR "/configs"))
    if (entry.path().extension() == ".toml") paths.push_back(entry.path());
  return paths;
}

TEST(ShippedConfigs, EachNamesEveryKeyOfItsTask) {
  const auto paths = shipped_configs();
  ASSERT_GE(paths.size(), 20u);
  for (const auto& path : paths) {
    const Config config = testing::load_config(path.string());
    const toml::table table = toml::parse_file(path.string());
    std::string missing;
    for (const KeySpec& spec : config.schema().keys())
      if (!table.at_path(spec.key)) missing += " " + spec.key;
    EXPECT_TRUE(missing.empty()) << path.filename() << " does not name:" << missing;
  }
}

}  // namespace
}  // namespace evodyn

#pragma once
// Writes a Config back as a TOML file that Config::load_file reads to the same
// values, so a run folder's config.toml re-runs the experiment as it was run.
#include <string>

#include "evodyn/config/config.hpp"

namespace evodyn {

std::string config_to_toml(const Config& config);

}  // namespace evodyn

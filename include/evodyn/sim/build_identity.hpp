#pragma once
// Which build this is, for `evodyn --version` and result.json: results are bit-identical only
// within one build, so users cite all three.
#include <nlohmann/json.hpp>
#include <string>

namespace evodyn {

// "evodyn 0.1.0 (commit 1a2b3c4), MuJoCo 2.2.2": what `evodyn --version` prints.
std::string version_text();
// The same as {"evodyn", "commit", "mujoco"}: what result.json records as "build".
nlohmann::json build_identity();

}  // namespace evodyn

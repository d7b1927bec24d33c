#pragma once
// What an experiment is, as `evodyn info --json` prints it: the task, its parameter and bit
// counts, the fingerprint of the files it reads, every setting in effect by section, the
// parameters by name. Who would evaluate it ("evaluation") is the caller's to add.
#include <nlohmann/json.hpp>

#include "evodyn/config/config.hpp"
#include "evodyn/eval/task.hpp"

namespace evodyn {

// Loads the task's model (compiling its MJCF, if it has one) to count its parameters.
nlohmann::json describe_experiment(const Config& config, TaskCatalog catalog);

}  // namespace evodyn

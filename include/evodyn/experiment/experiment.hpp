#pragma once
// An experiment is a config whose schema is the core keys (ga.*, encoding.*, run.*) plus the
// task.* keys of the task it names. Loading one picks that schema from a catalog of task kinds,
// so the config parser knows no tasks and a program decides which tasks it offers.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "evodyn/config/config.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/genome/encoding.hpp"
#include "evodyn/io/genome_file.hpp"

namespace evodyn {

// The keys every experiment has (task.name, ga.*, encoding.*, run.*).
Schema core_schema();
// core_schema() plus the keys of the named kind of `catalog`.
SchemaFor experiment_schemas(TaskCatalog catalog);

Config load_experiment(const std::string& path, TaskCatalog catalog);
Config experiment_from_toml(const std::string& text, const std::string& source, TaskCatalog catalog);
Config experiment_from_json(const nlohmann::json& j, const std::string& source, TaskCatalog catalog);
Config experiment_defaults(const std::string& task_name, TaskCatalog catalog);

GaSettings ga_settings(const Config& config);
// The encoding of `parameters` with the config's bit count, kind ranges and grid.
Encoding make_encoding(const Config& config, const std::vector<ParamSpec>& parameters);
// Loads the model of the task the config names (compiling its MJCF, if it has one).
TaskModelPtr load_task_model(const Config& config, TaskCatalog catalog);
// Sets task.sensors = off (a lesioned replay or film); `option` names what asked for it in the
// Error thrown when the task has no such key.
void switch_sensors_off(Config& config, const std::string& option);
// The files the config names, whose digest is the model's fingerprint, for messages:
// "task.model = mjcf/insect.xml", or "the task's files" when it names none.
std::string files_read_text(const Config& config);

// Reads a genome file and checks it against the architecture of its task: the parameter and
// bit counts must match. Errors name the file.
GenomeRecord read_genome(const std::filesystem::path& path, TaskCatalog catalog);
// The same for a genome file's text, read by the caller (which keeps it); `path` names it in errors.
GenomeRecord parse_genome(const std::string& text, const std::filesystem::path& path, TaskCatalog catalog);
GenomeRecord genome_from_json(const nlohmann::json& j, const std::string& source, TaskCatalog catalog);
// The genome in an experiment of another task kind (a planar "walker" genome on the 3-D insect,
// "walker3d"): every key both kinds know keeps its value; task.model and the keys only the other
// kind knows take its defaults. Its parameters are checked against the other kind's architecture
// (one line naming `source` when the counts differ).
GenomeRecord genome_for_task(GenomeRecord genome, const std::string& task_name, const std::string& source,
                             TaskCatalog catalog);

}  // namespace evodyn

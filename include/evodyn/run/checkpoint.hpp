#pragma once
// DIR/checkpoint.json: everything a run needs to continue bit-identically after
// an interruption (the config, the GA state between generations, the log
// history, the DPE zooms, each generation's best, the wall time of earlier sessions). Written atomically
// at every generation boundary.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "evodyn/run/lineage.hpp"
#include "evodyn/run/run_log.hpp"

namespace evodyn {

struct Checkpoint {
  nlohmann::json config;    // Config::to_json()
  nlohmann::json ga_state;  // GeneticAlgorithm::save_state()
  std::vector<LogRow> history;
  std::vector<DpeZoom> zooms;
  double seconds = 0.0;     // wall time spent by the sessions so far
  bool finished = false;
  nlohmann::json result;    // result.json's contents once finished
  std::string fingerprint;  // TaskModel::fingerprint() when the run started; empty in older checkpoints
  std::vector<LineageEntry> lineage;  // each generation's best; empty in older checkpoints
};

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);
// Errors name the file: missing, not JSON, not a checkpoint, malformed fields.
Checkpoint read_checkpoint(const std::filesystem::path& path);
// The same checks on a checkpoint's text; `source` names it in errors.
Checkpoint parse_checkpoint(const std::string& text, const std::string& source);

}  // namespace evodyn

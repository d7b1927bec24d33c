#pragma once
// The per-generation history of a run and the DPE zooms it made, as the text
// files of a run folder (log.csv, dpe.log) and as JSON for checkpoints. The files
// are always rendered from the whole history, so a resumed run can neither lose
// nor repeat a row.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evodyn/ga/genetic_algorithm.hpp"

namespace evodyn {

struct LogRow {
  GenerationStats stats;
  double seconds = 0.0;  // wall time since the run started, earlier sessions included
};

// Header and one row per generation; `seconds` is the last column and the only
// one that differs between otherwise identical runs.
std::string log_csv(const std::vector<LogRow>& rows);
// One line per zoom: generation, parameter name, half, old and new interval.
std::string dpe_log(const std::vector<DpeZoom>& zooms);

nlohmann::json to_json(const std::vector<LogRow>& rows);
std::vector<LogRow> log_rows_from_json(const nlohmann::json& j);
nlohmann::json to_json(const std::vector<DpeZoom>& zooms);
std::vector<DpeZoom> zooms_from_json(const nlohmann::json& j);

}  // namespace evodyn

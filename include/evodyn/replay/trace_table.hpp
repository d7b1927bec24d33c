#pragma once
// One played trial as named columns with one value per step: the rows `evodyn replay` writes
// to its CSV files, and what other front ends (the Python module) hand over as arrays, so both
// show the same numbers.
#include <cstdint>
#include <string>
#include <vector>

#include "evodyn/io/genome_file.hpp"

namespace evodyn {

struct TraceTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // [column][step]

  void add(std::string name, std::vector<double> values) {
    names.push_back(std::move(name));
    columns.push_back(std::move(values));
  }
};

// Entry k of every row of per-step rows (rows[step][k]), as a column.
template <class Rows>
std::vector<double> column_of(const Rows& rows, std::size_t k) {
  std::vector<double> column;
  column.reserve(rows.size());
  for (const auto& row : rows) column.push_back(static_cast<double>(row[k]));
  return column;
}

// The header line, then one line per step, each number in its shortest round-trip form.
std::string table_csv_header(const TraceTable& table);
std::string table_csv_rows(const TraceTable& table);

struct PlayOptions {
  std::size_t trial = 0;   // chemotaxis: which of the task's starts; walkers: which random start
  std::uint64_t seed = 1;  // as `evodyn replay --seed`
  bool lesion_sensors = false;
};

// Trial `trial` of `evodyn replay --seed S [--lesion]`: chemotaxis's trajectory.csv rows of
// that trial, a walker's trace_<trial>.csv (with --starts above `trial`). Throws Error when the
// task has no replay or has no such start.
TraceTable play_trial(const GenomeRecord& genome, const PlayOptions& options);

TraceTable play_chemotaxis_trial(const GenomeRecord& genome, const PlayOptions& options);
TraceTable play_walker_trial(const GenomeRecord& genome, const PlayOptions& options);
TraceTable play_walker3d_trial(const GenomeRecord& genome, const PlayOptions& options);

}  // namespace evodyn

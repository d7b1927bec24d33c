#include "evodyn/run/run_outputs.hpp"

#include <algorithm>
#include <cmath>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/plot.hpp"

namespace evodyn {

GenomeRecord genome_record(const SavedStructure& structure, const Encoding& encoding, const Config& config) {
  GenomeRecord r{config};
  r.bits = structure.bits;
  r.parameters = structure.parameters;
  for (const auto& p : encoding.params()) r.names.push_back(p.name);
  r.intervals = structure.intervals;
  r.error = structure.error;
  r.generation = structure.generation;
  return r;
}

void write_genome(const std::filesystem::path& path, const GenomeRecord& record) {
  write_file_atomically(path, genome_to_json(record).dump(2) + "\n");
}

void write_structures(const std::filesystem::path& path, const GeneticAlgorithm& ga, const Config& config) {
  nlohmann::json all = nlohmann::json::array();
  for (const SavedStructure& s : ga.saved_structures()) all.push_back(genome_to_json(genome_record(s, ga.encoding(), config)));
  write_file_atomically(path, all.dump(2) + "\n");
}

void save_error_figure(const std::filesystem::path& path, const std::vector<LogRow>& history,
                         const std::string& task_name) {
  Figure f;
  f.title = task_name + ": population mean and best error per generation";
  f.xlabel = "generation";
  f.ylabel = "error";
  Series mean{"population mean"}, best{"best of generation"};
  mean.color = "#1f77b4";
  best.color = "#d62728";
  bool positive = true;
  for (const LogRow& row : history) {
    mean.x.push_back(static_cast<double>(row.stats.generation));
    mean.y.push_back(row.stats.mean);
    best.x.push_back(static_cast<double>(row.stats.generation));
    best.y.push_back(row.stats.best);
    positive = positive && row.stats.mean > 0.0 && row.stats.best > 0.0;
  }
  f.log_y = positive;
  f.series = {mean, best};
  save_png(path, f);
}

}  // namespace evodyn

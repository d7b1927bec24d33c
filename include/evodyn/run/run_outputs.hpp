#pragma once
// The result files of a run folder, apart from the loop that produces them.
#include <filesystem>
#include <string>
#include <vector>

#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/eval/rescore.hpp"
#include "evodyn/run/run_log.hpp"

namespace evodyn {

GenomeRecord genome_record(const SavedStructure& structure, const Encoding& encoding, const Config& config);
void write_genome(const std::filesystem::path& path, const GenomeRecord& record);
// A JSON array of genome records, best first, each readable as a genome file.
void write_structures(const std::filesystem::path& path, const GeneticAlgorithm& ga, const Config& config);

// Population mean and best of each generation against generation (the paper's Fig. 4 axes),
// on a log scale when every value is positive.
void save_error_figure(const std::filesystem::path& path, const std::vector<LogRow>& history,
                         const std::string& task_name);

}  // namespace evodyn

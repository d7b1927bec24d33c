#pragma once
// `evodyn score`: a saved genome's error over fresh noisy draws, judged as the paper measures
// it (evolution-only settings such as trial-length jitter off) unless scored as evolved.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "evodyn/eval/evaluator.hpp"
#include "evodyn/io/genome_file.hpp"

namespace evodyn {

struct ScoreOptions {
  std::int64_t draws = 100;
  std::uint64_t seed = 1;  // draw k uses stream k of this seed
  int threads = 0;         // 0: one per core; no result depends on it
  bool as_evolved = false;
  // Applied to the config the genome is scored in (the CLI's --set and --model).
  std::function<void(Config&)> overrides;
  EvaluatorFactory evaluators;  // empty: threads of this process
};

// {"genome", "task", "as_evolved", "draws", "seed", "mean", "std", "diverged", "single_draw"
// and, for a task with a body, "model"}; `source` is the genome's file as given.
nlohmann::json score_genome(const GenomeRecord& genome, const std::string& source, TaskCatalog catalog,
                            const ScoreOptions& options);

}  // namespace evodyn

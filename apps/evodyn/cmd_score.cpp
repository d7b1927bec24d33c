// evodyn score: a saved genome's error over many fresh noisy draws (neuron states, leg
// angles), judged as the paper measures it: evolution-only settings such as trial-length
// jitter are off unless --as-evolved. The number to quote for an evolved controller.
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/experiment/score.hpp"

namespace evodyn::cli {
Command score_command() {
  return {"score", "Score a genome over many fresh noisy draws: mean and spread of its error", [](CLI::App& app) {
  struct Options {
    GenomeOptions genome;
    std::int64_t draws = 100;
    std::uint64_t seed = 1;
    int threads = 0;
    bool as_evolved = false, json = false;
  };
  auto o = std::make_shared<Options>();
  o->genome.add_to(app, "Score on another MJCF world or body (sets task.model)");
  app.add_option("--draws", o->draws, "Fresh draws to average over")->check(CLI::Range(1, 100000000));
  app.add_option("--seed", o->seed, "Seed of the draws (draw k uses stream k of this seed)");
  app.add_option("--threads", o->threads, "Worker threads (0: one per core); the result does not depend on it");
  app.add_flag("--as-evolved", o->as_evolved,
               "Keep evolution-only settings (e.g. task.duration_jitter) as the run had them");
  app.add_flag("--json", o->json, "Print as JSON");
  return CommandRun([o] {
    install_stop_handlers();  // its loops check for a stop request
    const GenomeRecord genome = o->genome.read();
    const nlohmann::json j =
        score_genome(genome, o->genome.path, tasks(),
                     {.draws = o->draws, .seed = o->seed, .threads = o->threads, .as_evolved = o->as_evolved,
                      .overrides = [o](Config& config) { o->genome.apply_overrides(config); },
                      .evaluators = job().evaluators});
    if (o->json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("%s: error %.6g +- %.6g over %lld draws%s (single draw during evolution: %.6g)\n",
                  o->genome.path.c_str(), j["mean"].get<double>(), j["std"].get<double>(),
                  static_cast<long long>(o->draws), o->as_evolved ? ", as evolved" : "", genome.error);
    }
    return 0;
  });
}};
}

}  // namespace evodyn::cli

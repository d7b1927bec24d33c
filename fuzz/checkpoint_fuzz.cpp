// libFuzzer harness: arbitrary bytes as a run's checkpoint.json, through every check
// `evodyn evolve --resume` makes before it continues (format, config, GA state shape).
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/run/checkpoint.hpp"
#include "evodyn/tasks/task_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz/checkpoint.json";
  try {
    const evodyn::Checkpoint checkpoint = evodyn::parse_checkpoint(text, source);
    const auto catalog = evodyn::shipped_task_kinds();
    const evodyn::Config config = evodyn::experiment_from_json(checkpoint.config, source, catalog);
    const auto model = evodyn::load_task_model(config, catalog);
    evodyn::GeneticAlgorithm ga(evodyn::ga_settings(config), evodyn::make_encoding(config, model->parameters()), 1);
    try {
      ga.restore_state(checkpoint.ga_state);
    } catch (const nlohmann::json::exception&) {
      // A resumed run reports these as "corrupt checkpoint: GA state: ...".
    }
    (void)ga.save_state();
  } catch (const evodyn::Error&) {
    // Rejected with a message: the expected outcome for bad input.
  }
  return 0;
}

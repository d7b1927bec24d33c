// libFuzzer harness: arbitrary bytes as a `--set KEY=VALUE` assignment, applied to the
// shipped chemotaxis experiment (string, integer, real, list and choice keys).
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/task_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const evodyn::Config base = evodyn::experiment_defaults("chemotaxis", evodyn::shipped_task_kinds());
  const std::string assignment(reinterpret_cast<const char*>(data), size);
  try {
    evodyn::Config config = base;
    config.set_from_string(assignment);
    (void)config.to_json();
  } catch (const evodyn::Error&) {
    // Rejected with a message: the expected outcome for bad input.
  }
  return 0;
}

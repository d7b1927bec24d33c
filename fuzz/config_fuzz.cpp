// libFuzzer harness: arbitrary bytes as an experiment config (TOML).
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/task_list.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/base/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    evodyn::Config config = evodyn::experiment_from_toml(text, "fuzz.toml", evodyn::shipped_task_kinds());
    (void)config.to_json();
  } catch (const evodyn::Error&) {
    // Rejected with a message: the expected outcome for bad input.
  }
  return 0;
}

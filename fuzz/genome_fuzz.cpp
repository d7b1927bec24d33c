// libFuzzer harness: arbitrary bytes as a genome file (best.json), through the checks
// `evodyn replay --genome` makes (JSON, config, architecture).
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/config/json_text.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/task_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto json = evodyn::parse_json_text(text, "fuzz.json: ");  // as parse_json_file reads it
    (void)evodyn::genome_from_json(json, "fuzz.json", evodyn::shipped_task_kinds());
  } catch (const evodyn::Error&) {
    // Rejected with a message: the expected outcome for bad input.
  }
  return 0;
}

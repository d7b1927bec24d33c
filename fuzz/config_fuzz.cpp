// libFuzzer harness: arbitrary bytes as an experiment config (TOML).
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/config.hpp"
#include "evodyn/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    evodyn::Config config = evodyn::Config::from_toml_string(text, "fuzz.toml");
    (void)config.to_json();
  } catch (const evodyn::Error&) {
    // Rejected with a message: the expected outcome for bad input.
  }
  return 0;
}

// libFuzzer harness: arbitrary bytes as a genome file (best.json).
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/io/genome_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto json = nlohmann::json::parse(text);
    (void)evodyn::genome_from_json(json, "fuzz.json");
  } catch (const nlohmann::json::exception&) {
  } catch (const evodyn::Error&) {
  }
  return 0;
}

// libFuzzer harness: arbitrary bytes as the template of `evodyn body --from`, varied to
// four legs per side and longer legs (every regenerating path of the generator).
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/body/insect_generator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  evodyn::InsectVariation variation;
  variation.legs_per_side = 4;
  variation.leg_length = 20.0;
  variation.hip_spacing = 10.0;
  variation.hip_range = 0.4;
  try {
    (void)evodyn::generate_insect(xml, "fuzz.xml", variation);
  } catch (const evodyn::Error&) {
    // Rejected with a message: the expected outcome for bad input.
  }
  return 0;
}

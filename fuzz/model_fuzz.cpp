// libFuzzer harness: arbitrary bytes as an MJCF model, through evodyn's loader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/sim/mujoco_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    auto model = evodyn::load_model_from_string(xml, "fuzz.xml");
    auto d = evodyn::make_data(model.get());
    for (int i = 0; i < 10; ++i) mj_step(model.get(), d.get());
  } catch (const evodyn::Error&) {
  }
  return 0;
}

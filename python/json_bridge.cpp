// JSON from the library (info, scores, analyses) handed over as plain Python values.
#include "bindings.hpp"

namespace evodyn::python {

py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

}  // namespace evodyn::python

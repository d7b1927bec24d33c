// Every evodyn::Error (and subclass) reaches Python as evodyn.Error with the CLI's one-line message.
#include "bindings.hpp"
#include "evodyn/base/error.hpp"

namespace evodyn::python {

void bind_errors(py::module_& m) {
  auto& error = py::register_exception<Error>(m, "Error", PyExc_Exception);
  error.doc() = "A bad input (config key, genome, MJCF file, option) or an output that cannot be written";
}

}  // namespace evodyn::python

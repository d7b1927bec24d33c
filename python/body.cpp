// evodyn.body: a varied insect MJCF, as `evodyn body` makes it.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "evodyn/body/insect_generator.hpp"
#include "evodyn/io/atomic_file.hpp"

namespace evodyn::python {

void bind_body(py::module_& m) {
  m.def(
      "body",
      [](const std::optional<std::filesystem::path>& out, const std::string& from, std::optional<int> legs,
         std::optional<double> leg_length, std::optional<double> hip_spacing, std::optional<double> hip_width,
         std::optional<double> torso_mass, std::optional<double> velocity_decay, std::optional<double> foot_mass,
         std::optional<double> hip_range) {
        const InsectVariation variation{legs,       leg_length,     hip_spacing, hip_width,
                                        torso_mass, velocity_decay, foot_mass,   hip_range};
        const VariedInsect body = make_varied_insect(from, variation, out ? out->string() : "the varied insect");
        if (out) write_file_atomically(*out, body.xml);
        return body.xml;
      },
      py::kw_only(), py::arg("out") = py::none(), py::arg("from_") = "insect.xml", py::arg("legs") = py::none(),
      py::arg("leg_length") = py::none(), py::arg("hip_spacing") = py::none(), py::arg("hip_width") = py::none(),
      py::arg("torso_mass") = py::none(), py::arg("velocity_decay") = py::none(), py::arg("foot_mass") = py::none(),
      py::arg("range") = py::none(),
      "The MJCF text of a varied insect (`evodyn body`'s options: legs per side, lengths, hips, masses, hip range "
      "`range`, velocity decay), checked to load as a walker; written atomically to `out` when given");
}

}  // namespace evodyn::python

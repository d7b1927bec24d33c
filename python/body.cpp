// evodyn.body: a varied insect MJCF, as `evodyn body` makes it.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "evodyn/tasks/walker/varied_insect.hpp"
#include "evodyn/io/atomic_file.hpp"

namespace evodyn::python {

void bind_body(py::module_& m) {
  m.def(
      "body",
      [](const std::optional<std::filesystem::path>& out, const std::string& from, std::optional<int> legs,
         std::optional<double> leg_length, std::optional<double> hip_spacing, std::optional<double> hip_width,
         std::optional<double> torso_mass, std::optional<double> velocity_decay, std::optional<double> foot_mass,
         std::optional<double> hip_range, std::optional<double> stance_force,
         std::optional<double> swing_acceleration, std::optional<double> swing_speed) {
        const InsectVariation variation{.legs_per_side = legs,
                                        .leg_length = leg_length,
                                        .hip_spacing = hip_spacing,
                                        .hip_width = hip_width,
                                        .torso_mass = torso_mass,
                                        .velocity_decay = velocity_decay,
                                        .foot_mass = foot_mass,
                                        .hip_range = hip_range,
                                        .stance_force = stance_force,
                                        .swing_acceleration = swing_acceleration,
                                        .swing_speed = swing_speed};
        const VariedInsect body = make_varied_insect(from, variation, out ? out->string() : "the varied insect");
        if (out) write_file_atomically(*out, body.xml);
        return body.xml;
      },
      py::kw_only(), py::arg("out") = py::none(), py::arg("from_") = "insect.xml", py::arg("legs") = py::none(),
      py::arg("leg_length") = py::none(), py::arg("hip_spacing") = py::none(), py::arg("hip_width") = py::none(),
      py::arg("torso_mass") = py::none(), py::arg("velocity_decay") = py::none(), py::arg("foot_mass") = py::none(),
      py::arg("range") = py::none(), py::arg("stance_force") = py::none(), py::arg("swing_acceleration") = py::none(),
      py::arg("swing_speed") = py::none(),
      "The MJCF text of a varied insect (`evodyn body`'s options: legs per side, lengths, hips, masses, hip range "
      "`range`, velocity decay, stance force, swing acceleration and speed), checked to load as a walker; written atomically to `out` when given");
}

}  // namespace evodyn::python

// evodyn.Config: an experiment's config, loaded as the CLI loads --config FILE --set KEY=VALUE,
// and evodyn.info, what `evodyn info --json` prints.
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "evodyn/cluster/cluster.hpp"
#include "evodyn/experiment/describe.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn::python {
namespace {

// TOML's spelling of a value, which Config::set_from_string parses against the key's type.
std::string toml_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::sequence>(value)) {
    std::string list = "[";
    for (const auto& item : value.cast<py::sequence>()) {
      if (!py::isinstance<py::int_>(item) && !py::isinstance<py::float_>(item))
        throw py::type_error("a list value must hold numbers, got " + py::repr(item).cast<std::string>());
      list += (list.size() > 1 ? ", " : "") + py::repr(item).cast<std::string>();
    }
    return list + "]";
  }
  throw py::type_error("a config value must be a bool, number, string or list of numbers, got " +
                       py::repr(value).cast<std::string>());
}

// `config` with a dict of overrides applied as the CLI's --set.
Config with_overrides(Config config, const py::dict& overrides) {
  for (const auto& assignment : assignments(overrides)) config.set_from_string(assignment);
  return config;
}

}  // namespace

std::vector<std::string> assignments(const py::dict& overrides) {
  std::vector<std::string> all;
  for (const auto& [key, value] : overrides) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("a config key must be a string such as 'ga.mutation_rate'");
    all.push_back(key.cast<std::string>() + "=" + toml_text(value));
  }
  return all;
}

void bind_config(py::module_& m) {
  py::class_<Config>(m, "Config", "An experiment's config: every key with the value in effect")
      .def_static(
          "load",
          [](const std::filesystem::path& path, const py::dict& overrides) {
            return with_overrides(load_experiment(path.string(), task_catalog()), overrides);
          },
          py::arg("path"), py::arg("overrides") = py::dict(),
          "Reads a TOML experiment; overrides such as {'ga.mutation_rate': 0.008} act as the CLI's --set")
      .def_static(
          "from_toml",
          [](const std::string& text, const py::dict& overrides) {
            return with_overrides(experiment_from_toml(text, "<toml text>", task_catalog()), overrides);
          },
          py::arg("text"), py::arg("overrides") = py::dict(), "Reads an experiment from TOML text, as load reads a file")
      .def_static(
          "defaults",
          [](const std::string& task, const py::dict& overrides) {
            return with_overrides(experiment_defaults(task, task_catalog()), overrides);
          },
          py::arg("task"), py::arg("overrides") = py::dict(),
          "The experiment of task `task` (shipped or registered) with every key at its default, then `overrides`")
      .def_property_readonly("task", &Config::task_name)
      .def_property_readonly("source", &Config::source)
      .def("as_dict", [](const Config& c) { return to_python(c.to_json()); }, "Every key and its value")
      .def("keys", [](const Config& c) { return to_python(c.to_json()).attr("keys")(); })
      .def("__contains__", [](const Config& c, const std::string& key) { return c.schema().find(key) != nullptr; })
      .def("__getitem__",
           [](const Config& c, const std::string& key) {
             const nlohmann::json all = c.to_json();
             if (!all.contains(key)) throw py::key_error(key);
             return to_python(all[key]);
           })
      .def("__repr__", [](const Config& c) { return "<evodyn.Config " + c.task_name() + " from " + c.source() + ">"; });

  m.def(
      "info",
      [](const Config& config) {
        nlohmann::json j = describe_experiment(config, task_catalog());
        j["evaluation"] = {{"mpi_built", cluster_supported()}, {"ranks", 1}};
        return to_python(j);
      },
      py::arg("config"), "What `evodyn info --json` prints for this config");
}

}  // namespace evodyn::python

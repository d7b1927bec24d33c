#pragma once
// The parts of the Python module `evodyn`, one concept each; module.cpp adds them in order.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

#include "evodyn/eval/task.hpp"
#include "evodyn/io/genome_file.hpp"

namespace evodyn::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_config(py::module_& m);
void bind_genome(py::module_& m);
void bind_episodes(py::module_& m);
void bind_analysis(py::module_& m);
void bind_body(py::module_& m);
void bind_evolution(py::module_& m);
void bind_render(py::module_& m);
void bind_python_task(py::module_& m);

// The shipped task kinds and the ones registered from Python (python_task.cpp), as a copy:
// a registration during a call cannot move the kinds that call is using.
std::vector<TaskKind> task_catalog();
// Whether a Ctrl-C landed inside a Python task since the last call (the call clears it).
bool python_task_interrupted();

// Points base/data_dir.hpp at the shipped files that lie beside this module.
void find_shipped_files();

// A JSON value as the dicts, lists and numbers json.loads would give.
py::object to_python(const nlohmann::json& value);

// KEY=VALUE assignments (the CLI's --set) of a dict {"ga.mutation_rate": 0.008}; a value of the
// wrong kind raises TypeError.
std::vector<std::string> assignments(const py::dict& overrides);

// A genome and the file it was read from, which reports name.
struct Genome {
  GenomeRecord record;
  std::string source;
};

}  // namespace evodyn::python

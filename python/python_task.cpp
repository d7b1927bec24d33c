// evodyn.register_task: a task written in Python (a function from decoded parameters to an
// error) that the GA evolves like a shipped one, for prototyping. Each evaluation holds the GIL,
// so worker threads take turns: slower than a C++ task, and documented as such.
//
// A Ctrl-C that lands inside the function does not abandon the generation: the evaluation is
// repeated (the function sees the same parameters and seed) and the interrupt is raised once the
// generation's checkpoint is written (see python_task_interrupted).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <memory>

#include "bindings.hpp"
#include "evodyn/tasks/task_list.hpp"

namespace evodyn::python {
namespace {

std::atomic<bool> interrupted{false};

ParamKind kind_named(const std::string& name) {
  for (ParamKind kind : {ParamKind::TimeConstant, ParamKind::Threshold, ParamKind::Weight, ParamKind::InputWeight})
    if (name == to_string(kind)) return kind;
  throw py::value_error("unknown parameter kind '" + name +
                        "' (time_constant, threshold, weight or input_weight: the kind sets the range, from "
                        "encoding.<kind>_range)");
}

// What the user registered. Only touched with the GIL held, except for copies of the pointer.
struct Definition {
  std::string name;
  std::vector<ParamSpec> parameters;
  py::object error;
  double worst_error;
  bool seeded;

  ~Definition() {
    if (!Py_IsInitialized()) {
      error.release();  // the interpreter is gone: nothing to decrement
      return;
    }
    py::gil_scoped_acquire gil;
    error = py::object();
  }
};
using DefinitionPtr = std::shared_ptr<const Definition>;

class PythonEpisode final : public Episode {
 public:
  explicit PythonEpisode(DefinitionPtr definition) : definition_(std::move(definition)) {}

  double evaluate(std::span<const double> params, Rng& rng) override {
    const std::uint64_t seed = definition_->seeded ? rng.next() : 0;
    py::gil_scoped_acquire gil;
    for (;;) {
      try {
        const py::array_t<double> x(static_cast<py::ssize_t>(params.size()), params.data());
        const py::object value = definition_->seeded ? definition_->error(x, seed) : definition_->error(x);
        if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value) &&
            !py::hasattr(value, "__float__"))
          throw Error("task '" + definition_->name + "': the error function returned " +
                      py::repr(value).cast<std::string>() + ", not a number");
        const double error = value.cast<double>();
        if (!std::isfinite(error)) throw EpisodeDiverged("task '" + definition_->name + "': the error is not finite");
        return error;
      } catch (py::error_already_set& e) {
        if (e.matches(PyExc_KeyboardInterrupt)) {
          interrupted = true;
          continue;
        }
        throw Error("task '" + definition_->name + "': " + e.what());
      }
    }
  }

 private:
  DefinitionPtr definition_;
};

class PythonModel final : public TaskModel {
 public:
  explicit PythonModel(DefinitionPtr definition) : definition_(std::move(definition)) {}
  const std::vector<ParamSpec>& parameters() const override { return definition_->parameters; }
  double worst_error() const override { return definition_->worst_error; }
  std::unique_ptr<Episode> start_episode() const override { return std::make_unique<PythonEpisode>(definition_); }

 private:
  DefinitionPtr definition_;
};

// Never destroyed: its definitions hold Python objects, which must not outlive the interpreter.
std::vector<TaskKind>& registered() {
  static auto* kinds = new std::vector<TaskKind>();
  return *kinds;
}

TaskKind kind_of(const DefinitionPtr& definition, const std::string& summary) {
  return {.name = definition->name,
          .summary = summary,
          .declare_keys = {},
          .parameters = [definition](const Config&) { return definition->parameters; },
          .load = [definition](const Config&) -> TaskModelPtr { return std::make_shared<PythonModel>(definition); }};
}

std::vector<ParamSpec> specs_of(const py::sequence& parameters) {
  std::vector<ParamSpec> specs;
  for (const auto& item : parameters) {
    if (py::isinstance<py::str>(item)) {
      specs.push_back({item.cast<std::string>(), ParamKind::Weight});
    } else if (py::isinstance<py::tuple>(item) && py::len(item) == 2) {
      const auto pair = item.cast<py::tuple>();
      specs.push_back({pair[0].cast<std::string>(), kind_named(pair[1].cast<std::string>())});
    } else {
      throw py::type_error("a parameter is a name or a (name, kind) pair, got " + py::repr(item).cast<std::string>());
    }
  }
  if (specs.empty()) throw py::value_error("a task needs at least one parameter");
  return specs;
}

}  // namespace

std::vector<TaskKind> task_catalog() {
  std::vector<TaskKind> all = shipped_task_kinds();
  all.insert(all.end(), registered().begin(), registered().end());
  return all;
}

bool python_task_interrupted() { return interrupted.exchange(false); }

void bind_python_task(py::module_& m) {
  m.def(
      "register_task",
      [](const std::string& name, const py::sequence& parameters, const py::function& error, double worst_error,
         bool seeded, const std::string& summary) {
        for (const auto& kind : shipped_task_kinds())
          if (kind.name == name) throw py::value_error("'" + name + "' is a shipped task; choose another name");
        if (!std::isfinite(worst_error)) throw py::value_error("worst_error must be finite");
        // pybind11 looks numpy's C API up in a function-local static on first use. Were that first
        // use an evaluation, a second worker holding the GIL would wait on the static's guard while
        // the first, importing numpy, waits for the GIL: a deadlock. Look it up here, once.
        py::array_t<double> warm_numpy_api(0);
        auto definition = std::make_shared<const Definition>(
            Definition{name, specs_of(parameters), error, worst_error, seeded});
        auto& kinds = registered();
        const TaskKind kind = kind_of(definition, summary.empty() ? "a task written in Python" : summary);
        for (auto& known : kinds)
          if (known.name == name) {
            known = kind;  // a notebook cell run again redefines its task
            return;
          }
        kinds.push_back(kind);
      },
      py::arg("name"), py::arg("parameters"), py::arg("error"), py::kw_only(), py::arg("worst_error"),
      py::arg("seeded") = false, py::arg("summary") = "",
      "Registers a task written in Python under `name` (a config's task.name). `parameters` lists names, or "
      "(name, kind) pairs whose kind (weight, threshold, time_constant, input_weight) sets the range from "
      "encoding.<kind>_range; a name alone is a weight. error(x) gets the decoded parameters as a numpy "
      "array and returns the error (lower is better); with seeded=True it is called error(x, seed), seed an "
      "integer drawn from the run's random stream for that evaluation, so a noisy task stays reproducible. "
      "worst_error is given to an evaluation whose error is not finite. Each call holds the GIL: a Python task "
      "is for prototyping, slower than a C++ one.");
}

}  // namespace evodyn::python

// evodyn.Evolution: an evolution run in a run folder, driven a generation at a time. Each step
// continues the run from its checkpoint for one generation (the run layer's pause), so stepping,
// stopping with Ctrl-C between generations and resuming end with the files of an uninterrupted
// `evodyn evolve`.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "bindings.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/run/checkpoint.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "evodyn/sim/build_identity.hpp"

namespace evodyn::python {
namespace {

namespace fs = std::filesystem;

class Evolution {
 public:
  // A new run of `config`, or (no config) the run whose checkpoint is in `dir`.
  Evolution(std::optional<Config> config, fs::path dir, std::optional<int> threads)
      : config_(std::move(config)), dir_(std::move(dir)), threads_(threads), started_(!config_) {
    // As `evodyn evolve --threads N`: the run's config records it (no result depends on it).
    if (config_ && threads_) config_->set("run.threads", std::int64_t{*threads_});
  }

  py::dict step() {
    RunSummary s;
    const std::vector<TaskKind> catalog = task_catalog();
    {
      py::gil_scoped_release evaluating;
      RunOptions options;
      options.threads = threads_;
      options.pause_after_generations = 1;
      options.build = build_identity();
      s = started_ ? resume_run(dir_, catalog, options) : start_run(*config_, dir_, catalog, options);
    }
    started_ = true;
    finished_ = s.finished;
    if (python_task_interrupted()) {  // the generation was finished and checkpointed first
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
    return summary(s);
  }

  // Ctrl-C is seen between generations, where the checkpoint on disk is whole.
  py::dict run(const py::object& callback) {
    py::dict last;
    while (!finished_) {
      last = step();
      if (!callback.is_none()) callback(last);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return last;
  }

  bool finished() const { return finished_; }
  const fs::path& dir() const { return dir_; }

 private:
  static py::dict summary(const RunSummary& s) {
    py::dict d;
    d["finished"] = s.finished;
    d["stop_reason"] = s.stop_reason;
    d["generations"] = s.generations;
    d["trials"] = s.trials;
    d["seconds"] = s.seconds;
    d["selected_error"] = s.selected_error;
    if (s.finished) {
      d["chosen_rank"] = s.chosen_rank;
      d["rescored_mean"] = s.rescored_mean;
      d["rescored_std"] = s.rescored_std;
      d["rescore_draws"] = s.rescore_draws;
    }
    return d;
  }

  std::optional<Config> config_;
  fs::path dir_;
  std::optional<int> threads_;
  bool started_ = false;
  bool finished_ = false;
};

}  // namespace

void bind_evolution(py::module_& m) {
  py::class_<Evolution>(m, "Evolution", "An evolution run in a run folder, as `evodyn evolve` makes it")
      .def(py::init([](const Config& config, const fs::path& out, std::optional<int> threads) {
             return Evolution(config, out, threads);
           }),
           py::arg("config"), py::kw_only(), py::arg("out"), py::arg("threads") = py::none(),
           "A new run of `config` in the folder `out` (created at the first step; it must not hold a run)")
      .def_static(
          "resume",
          [](const fs::path& dir, std::optional<int> threads) {
            read_checkpoint(dir / "checkpoint.json");  // a missing or corrupt one fails here, not at the first step
            return Evolution(std::nullopt, dir, threads);
          },
          py::arg("dir"), py::kw_only(), py::arg("threads") = py::none(), "Continues the run in `dir` from its checkpoint")
      .def("step", &Evolution::step, "Evaluates and breeds one generation; a summary of where the run stands")
      .def("run", &Evolution::run, py::arg("callback") = py::none(),
           "Steps until the run ends, calling callback(summary) after each generation; Ctrl-C stops it between "
           "generations, resumable")
      .def_property_readonly("finished", &Evolution::finished)
      .def_property_readonly("dir", &Evolution::dir)
      .def_property_readonly("log",
                             [](const Evolution& e) {
                               // pandas' default parser can miss a double by an ulp; log.csv holds exact ones.
                               return py::module_::import("pandas").attr("read_csv")(
                                   (e.dir() / "log.csv").string(), py::arg("float_precision") = "round_trip");
                             },
                             "log.csv as a pandas DataFrame, one row per generation, each number as written")
      .def_property_readonly(
          "best",
          [](const Evolution& e) {
            const fs::path path = e.dir() / "best.json";
            return Genome{read_genome(path, task_catalog()), path.string()};
          },
          "best.json: the best genome so far, the chosen one once the run finished");
}

}  // namespace evodyn::python

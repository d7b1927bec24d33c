// evodyn.play: one trial of a saved genome, step by step, as arrays: the numbers of the CSV
// `evodyn replay` writes for that trial (replay/trace_table.hpp makes both).
#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "evodyn/replay/trace_table.hpp"

namespace evodyn::python {

void bind_episodes(py::module_& m) {
  m.def(
      "play",
      [](const Genome& genome, std::size_t trial, std::uint64_t seed, bool lesion) {
        TraceTable table;
        {
          py::gil_scoped_release playing;
          table = play_trial(genome.record, {.trial = trial, .seed = seed, .lesion_sensors = lesion});
        }
        py::dict arrays;
        for (std::size_t c = 0; c < table.names.size(); ++c)
          arrays[py::str(table.names[c])] = py::array_t<double>(static_cast<py::ssize_t>(table.columns[c].size()),
                                                                table.columns[c].data());
        return arrays;
      },
      py::arg("genome"), py::kw_only(), py::arg("trial") = 0, py::arg("seed") = 1, py::arg("lesion") = false,
      "Plays trial `trial` as `evodyn replay --seed SEED [--lesion]` does: a dict of one array per column of its "
      "CSV (chemotaxis: the task's start `trial`; walkers: random start `trial`, trace_<trial>.csv)");
}

}  // namespace evodyn::python

// evodyn.Genome: a saved genome (best.json), checked against its task as the CLI reads
// --genome FILE, and evodyn.score, what `evodyn score --json` prints.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/experiment/score.hpp"
#include "evodyn/run/run_outputs.hpp"

namespace evodyn::python {

void bind_genome(py::module_& m) {
  py::class_<Genome>(m, "Genome", "A saved genome: its experiment's config, bits, decoded parameters and scores")
      .def_static(
          "load",
          [](const std::filesystem::path& path) { return Genome{read_genome(path, task_catalog()), path.string()}; },
          py::arg("path"), "Reads a genome file (best.json, or one record of structures.json saved alone)")
      .def(
          "save", [](const Genome& g, const std::filesystem::path& path) { write_genome(path, g.record); }, py::arg("path"),
          "Writes the genome file atomically (a temporary, then renamed)")
      .def_property_readonly("parameters",
                             [](const Genome& g) {
                               py::dict named;
                               for (std::size_t k = 0; k < g.record.names.size(); ++k)
                                 named[py::str(g.record.names[k])] = g.record.parameters[k];
                               return named;
                             })
      .def_property_readonly("bits", [](const Genome& g) { return bits_to_string(g.record.bits); })
      .def_property_readonly("error", [](const Genome& g) { return g.record.error; },
                             "The single noisy draw that selected it")
      .def_property_readonly("generation", [](const Genome& g) { return g.record.generation; })
      .def_property_readonly("config", [](const Genome& g) { return g.record.config; })
      .def_property_readonly("task", [](const Genome& g) { return g.record.config.task_name(); })
      .def_property_readonly("source", [](const Genome& g) { return g.source; })
      .def("as_dict", [](const Genome& g) { return to_python(genome_to_json(g.record)); }, "The genome file's JSON")
      .def("__repr__", [](const Genome& g) {
        return "<evodyn.Genome " + g.record.config.task_name() + " from " + g.source + ">";
      });

  m.def(
      "score",
      [](const Genome& genome, std::int64_t draws, std::uint64_t seed, int threads, bool as_evolved,
         const py::dict& overrides) {
        if (draws < 1) throw py::value_error("draws must be at least 1");
        const std::vector<std::string> set = assignments(overrides);
        nlohmann::json j;
        const std::vector<TaskKind> catalog = task_catalog();
        {
          py::gil_scoped_release evaluating;
          j = score_genome(genome.record, genome.source, catalog,
                           {.draws = draws, .seed = seed, .threads = threads, .as_evolved = as_evolved,
                            .overrides = [&set](Config& config) {
                              for (const auto& assignment : set) config.set_from_string(assignment);
                            }});
        }
        return to_python(j);
      },
      py::arg("genome"), py::kw_only(), py::arg("draws") = 100, py::arg("seed") = 1, py::arg("threads") = 0,
      py::arg("as_evolved") = false, py::arg("overrides") = py::dict(),
      "The genome's error over fresh noisy draws, as `evodyn score --json` prints it");
}

}  // namespace evodyn::python

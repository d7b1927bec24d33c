// evodyn.analyze_gait and evodyn.analyze_behavior: what `evodyn analyze gait --json` and
// `evodyn analyze behavior --json` print, from the analysis layer they call.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "evodyn/analysis/behavior_report.hpp"
#include "evodyn/analysis/gait_walks.hpp"

namespace evodyn::python {
namespace {

std::function<void(Config&)> applying(std::vector<std::string> set) {
  return [set = std::move(set)](Config& config) {
    for (const auto& assignment : set) config.set_from_string(assignment);
  };
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def(
      "analyze_gait",
      [](const Genome& genome, int walks, std::uint64_t seed, bool lesion, double duration,
         std::optional<double> transient, double tolerance, const py::dict& overrides) {
        if (walks < 1) throw py::value_error("walks must be at least 1");
        const auto set = applying(assignments(overrides));
        nlohmann::json report;
        {
          py::gil_scoped_release walking;
          const GaitWalks all(genome.record, genome.source,
                              {.seed = seed, .lesion = lesion, .duration = duration, .transient = transient,
                               .tolerance = tolerance},
                              set);
          const GaitWalk first = all.walk(0);
          std::vector<GaitSummary> summaries = {all.analyze(first)};
          for (int k = 1; k < walks; ++k) summaries.push_back(all.analyze(all.walk(static_cast<std::uint64_t>(k))));
          report = all.report(first, summaries);
        }
        return to_python(report);
      },
      py::arg("genome"), py::kw_only(), py::arg("walks") = 1, py::arg("seed") = 1, py::arg("lesion") = false,
      py::arg("duration") = 0.0, py::arg("transient") = py::none(), py::arg("tolerance") = 0.1,
      py::arg("overrides") = py::dict(),
      "What `evodyn analyze gait --json` prints: the first walk's gait, and with walks > 1 the tally of all");

  m.def(
      "analyze_behavior",
      [](const Genome& genome, int starts, std::uint64_t seed, std::vector<std::vector<double>> explicit_starts,
         const py::dict& overrides) {
        for (const auto& start : explicit_starts)
          if (start.size() != 3) throw py::value_error("each start is [x, y, heading in degrees]");
        BehaviorRequest request{.random_starts = starts, .seed = seed, .explicit_starts = std::move(explicit_starts),
                                .overrides = applying(assignments(overrides))};
        nlohmann::json report;
        {
          py::gil_scoped_release playing;
          report = analyze_behavior(genome.record, genome.source, request).json;
        }
        return to_python(report);
      },
      py::arg("genome"), py::kw_only(), py::arg("starts") = 0, py::arg("seed") = 1,
      py::arg("explicit_starts") = std::vector<std::vector<double>>{}, py::arg("overrides") = py::dict(),
      "What `evodyn analyze behavior --json` prints: chemotaxis success, near-patch class, approach strategy");
}

}  // namespace evodyn::python

// evodyn.analyze_gait, evodyn.analyze_behavior and evodyn.scripted_gait: what `evodyn analyze
// gait --json`, `analyze behavior --json` and `analyze scripted --json` print, from the analysis
// layer they call.
#include <pybind11/stl.h>

#include <map>

#include "bindings.hpp"
#include "evodyn/analysis/behavior_report.hpp"
#include "evodyn/analysis/gait_walks.hpp"
#include "evodyn/analysis/scripted_gait.hpp"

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
         const py::dict& overrides, const std::map<std::string, double>& criteria) {
        for (const auto& start : explicit_starts)
          if (start.size() != 3) throw py::value_error("each start is [x, y, heading in degrees]");
        BehaviorRequest request{.random_starts = starts, .seed = seed, .explicit_starts = std::move(explicit_starts),
                                .overrides = applying(assignments(overrides)),
                                .criteria = {criteria.begin(), criteria.end()}};
        nlohmann::json report;
        {
          py::gil_scoped_release playing;
          report = analyze_behavior(genome.record, genome.source, request).json;
        }
        return to_python(report);
      },
      py::arg("genome"), py::kw_only(), py::arg("starts") = 0, py::arg("seed") = 1,
      py::arg("explicit_starts") = std::vector<std::vector<double>>{}, py::arg("overrides") = py::dict(),
      py::arg("criteria") = std::map<std::string, double>{},
      "What `evodyn analyze behavior --json` prints: chemotaxis success, near-patch class, approach strategy; "
      "criteria sets the classifier's thresholds by name, as --criterion does");

  m.def(
      "scripted_gait",
      [](const Config& config, const std::string& gait, std::optional<double> period, std::optional<double> duty,
         double duration, double stance_command, double swing_command, int threads) {
        if (!(duration > 0.0)) throw py::value_error("duration must be positive");
        ScriptedRequest request{.duration = duration, .period = period, .duty = duty, .threads = threads};
        request.base.pattern = parse_scripted_pattern(gait);
        request.base.stance_command = stance_command;
        request.base.swing_command = swing_command;
        nlohmann::json report;
        {
          py::gil_scoped_release walking;
          report = scripted_report(config, search_scripted_gait(config, request), duration);
        }
        return to_python(report);
      },
      py::arg("config"), py::kw_only(), py::arg("gait") = "tripod", py::arg("period") = py::none(),
      py::arg("duty") = py::none(), py::arg("duration") = 220.0, py::arg("stance_command") = -1.0,
      py::arg("swing_command") = 1.0, py::arg("threads") = 0,
      "What `evodyn analyze scripted --json` prints: an open-loop tripod or pronk walked on the insect `config` "
      "names (a walker or walker3d experiment), at a period and duty or the best of the default grid");
}

}  // namespace evodyn::python

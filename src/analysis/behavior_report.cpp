#include "evodyn/analysis/behavior_report.hpp"

#include <map>
#include <numbers>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

nlohmann::json approach_json(const ApproachBehavior& a) {
  return {{"class", a.label}, {"duration", a.duration}, {"reversal_rate", a.reversal_rate}, {"bias", a.bias}};
}

nlohmann::json trial_json(const TrialBehavior& t) {
  const auto& n = t.near_patch;
  return {{"start", {t.start.x, t.start.y, t.start.heading * 180.0 / std::numbers::pi}},
          {"final_distance", t.distance_at_duration},
          {"distance_at_twice_duration", t.distance_at_twice},
          {"success", t.success},
          {"remains", t.remains},
          {"near_patch",
           {{"class", n.label}, {"arrival_time", n.arrival_time}, {"mean_speed", n.mean_speed},
            {"gyration_radius", n.gyration_radius}, {"mean_distance", n.mean_distance},
            {"distance_cv", n.distance_cv}, {"crossings", n.crossings}}},
          {"approach", {{"far", approach_json(t.far)}, {"near", approach_json(t.near)}}}};
}

nlohmann::json criteria_json(const BehaviorCriteria& c) {
  nlohmann::json named = nlohmann::json::object();
  for (const auto& name : behavior_criterion_names()) named[name] = behavior_criterion(c, name);
  return named;
}

nlohmann::json summarize(const std::vector<TrialBehavior>& trials, const BehaviorCriteria& c) {
  std::map<std::string, int> near, far;
  double squared = 0.0;
  int success = 0, remains = 0, switches = 0;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& t : trials) {
    list.push_back(trial_json(t));
    ++near[t.near_patch.label];
    ++far[t.far.label];
    squared += t.distance_at_duration * t.distance_at_duration;
    success += t.success;
    remains += t.remains;
    switches += t.far.label == "klinotaxis" && t.near.label == "tropotaxis";
  }
  const double n = static_cast<double>(trials.size());
  return {{"trials", list},
          {"within_radius", c.success_radius},
          {"criteria", criteria_json(c)},
          {"success_fraction", success / n},
          {"remains_fraction", remains / n},
          {"mean_squared_distance", squared / n},
          {"near_patch_classes", near},
          {"far_approach_classes", far},
          {"klinotaxis_to_tropotaxis", switches}};
}

}  // namespace

BehaviorReport analyze_behavior(GenomeRecord genome, const std::string& source, const BehaviorRequest& request) {
  if (genome.config.task_name() != "chemotaxis") throw Error(source + ": not a chemotaxis genome");
  if (request.overrides) request.overrides(genome.config);
  const ChemotaxisModel model(genome.config);
  ChemotaxisEpisode episode(model);
  episode.agent().set_parameters(genome.parameters);
  BehaviorReport report;
  report.criteria.success_radius = genome.config.get_double("task.success_radius");
  for (const auto& [name, value] : request.criteria) set_behavior_criterion(report.criteria, name, value);
  const auto starts = play_starts(model, request.explicit_starts, request.random_starts, request.seed);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    Rng rng = play_rng(request.seed, k);
    report.trials.push_back(analyze_chemotaxis_trial(episode, starts[k], rng, report.criteria));
  }
  report.json = summarize(report.trials, report.criteria);
  return report;
}

}  // namespace evodyn

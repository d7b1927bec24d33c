// evodyn analyze behavior: how a chemotaxis genome gets to the patch and what it does
// there, from the task's starts or fresh random ones; see
// include/evodyn/tasks/chemotaxis_analysis.hpp for the criteria.
#include <iomanip>
#include <iostream>
#include <map>
#include <numbers>

#include "command.hpp"
#include "evodyn/analysis/chemotaxis_behavior.hpp"

namespace evodyn::cli {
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
          {"success_fraction", success / n},
          {"remains_fraction", remains / n},
          {"mean_squared_distance", squared / n},
          {"near_patch_classes", near},
          {"far_approach_classes", far},
          {"klinotaxis_to_tropotaxis", switches}};
}

}  // namespace

Command analyze_behavior_command() {
  return {"analyze behavior", "Chemotaxis: success, remains at 2T, near-patch class, klinotaxis vs tropotaxis", [](CLI::App& app) {
  struct Options {
    GenomeOptions genome;
    int starts = 0;
    std::uint64_t seed = 1;
    std::vector<std::vector<double>> explicit_starts;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  o->genome.add_to(app, "Play in another MJCF world (sets task.model)");
  app.add_option("--starts", o->starts, "Use N random starts instead of the task's own");
  app.add_option("--seed", o->seed, "Seed of random starts and neuron states");
  app.add_option("--start", o->explicit_starts, "An explicit start X,Y,HEADING (px, px, degrees; repeatable)")
      ->delimiter(',')
      ->expected(3);
  app.add_flag("--json", o->json, "Print JSON");
  return CommandRun([o] {
    GenomeRecord genome = o->genome.read();
    if (genome.config.task_name() != "chemotaxis") throw Error(o->genome.path + ": not a chemotaxis genome");
    o->genome.apply_overrides(genome.config);
    const ChemotaxisModel model(genome.config);
    ChemotaxisEpisode episode(model);
    episode.agent().set_parameters(genome.parameters);
    BehaviorCriteria criteria;
    criteria.success_radius = genome.config.get_double("task.success_radius");
    const auto starts = play_starts(model, o->explicit_starts, o->starts, o->seed);
    std::vector<TrialBehavior> trials;
    for (std::size_t k = 0; k < starts.size(); ++k) {
      Rng rng = play_rng(o->seed, k);
      trials.push_back(analyze_chemotaxis_trial(episode, starts[k], rng, criteria));
    }
    const nlohmann::json report = summarize(trials, criteria);
    if (o->json) {
      std::cout << report.dump(2) << "\n";
      return 0;
    }
    std::cout << std::fixed << std::setprecision(1);
    std::cout << "start (x, y, heading)        d(T)   d(2T)  near patch    far approach  near approach\n";
    for (const auto& t : trials)
      std::cout << std::setw(7) << t.start.x << std::setw(7) << t.start.y << std::setw(7)
                << t.start.heading * 180 / std::numbers::pi << "       " << std::setw(7) << t.distance_at_duration
                << std::setw(7) << t.distance_at_twice << "  " << std::left << std::setw(14) << t.near_patch.label
                << std::setw(14) << t.far.label << t.near.label << std::right << "\n";
    std::cout << std::setprecision(3) << "success_fraction " << report["success_fraction"].get<double>()
              << " (within " << criteria.success_radius << " px at T)\nremains_fraction "
              << report["remains_fraction"].get<double>() << " (also at 2T)\nmean_squared_distance "
              << report["mean_squared_distance"].get<double>() << "\nnear_patch_classes "
              << report["near_patch_classes"].dump() << "\nfar_approach_classes "
              << report["far_approach_classes"].dump() << "\n";
    return 0;
  });
}};
}

}  // namespace evodyn::cli

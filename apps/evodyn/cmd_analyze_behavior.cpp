// evodyn analyze behavior: how a chemotaxis genome gets to the patch and what it does
// there, from the task's starts or fresh random ones; see
// include/evodyn/analysis/chemotaxis_behavior.hpp for the criteria.
#include <iomanip>
#include <iostream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "command.hpp"
#include "evodyn/analysis/behavior_report.hpp"
#include "evodyn/base/error.hpp"

namespace evodyn::cli {
namespace {

std::pair<std::string, double> criterion_assignment(const std::string& assignment) {
  const auto equals = assignment.find('=');
  std::size_t used = 0;
  double value = 0.0;
  try {
    if (equals != std::string::npos) value = std::stod(assignment.substr(equals + 1), &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (equals == std::string::npos || equals == 0 || used == 0 || equals + 1 + used != assignment.size())
    throw Error("--criterion " + assignment + ": expected NAME=NUMBER");
  return {assignment.substr(0, equals), value};
}

}  // namespace

Command analyze_behavior_command() {
  return {"analyze behavior", "Chemotaxis: success, remains at 2T, near-patch class, klinotaxis vs tropotaxis", [](CLI::App& app) {
  struct Options {
    GenomeOptions genome;
    int starts = 0;
    std::uint64_t seed = 1;
    std::vector<std::vector<double>> explicit_starts;
    std::vector<std::string> criteria;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  o->genome.add_to(app, "Play in another MJCF world (sets task.model)");
  app.add_option("--starts", o->starts, "Use N random starts instead of the task's own");
  app.add_option("--seed", o->seed, "Seed of random starts and neuron states");
  app.add_option("--start", o->explicit_starts, "An explicit start X,Y,HEADING (px, px, degrees; repeatable)")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--criterion", o->criteria,
                 "Set a classifier threshold: NAME=VALUE (repeatable; names in "
                 "include/evodyn/analysis/chemotaxis_behavior.hpp, e.g. reversal_turn_rate=0.15)");
  app.add_flag("--json", o->json, "Print JSON");
  return CommandRun([o] {
    std::vector<std::pair<std::string, double>> thresholds;
    for (const auto& assignment : o->criteria) thresholds.push_back(criterion_assignment(assignment));
    const BehaviorReport analysis =
        analyze_behavior(o->genome.read(), o->genome.path,
                         {.random_starts = o->starts, .seed = o->seed, .explicit_starts = o->explicit_starts,
                          .overrides = [o](Config& config) { o->genome.apply_overrides(config); },
                          .criteria = thresholds});
    const nlohmann::json& report = analysis.json;
    const BehaviorCriteria& criteria = analysis.criteria;
    if (o->json) {
      std::cout << report.dump(2) << "\n";
      return 0;
    }
    std::cout << std::fixed << std::setprecision(1);
    std::cout << "start (x, y, heading)        d(T)   d(2T)  near patch    far approach  near approach\n";
    for (const auto& t : analysis.trials)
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

// evodyn analyze scripted: walk a body with a fixed open-loop tripod or pronk, no controller: the
// distance a body allows each gait, for a given period and duty or the best of a grid of them.
// The planar insect by default; an experiment config (or --task walker3d) names the body and
// its settings, so the 3-D insect walks with its gravity, timestep and double stance.
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "evodyn/analysis/scripted_gait.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/walker3d/record_json.hpp"

namespace evodyn::cli {
namespace {

struct Options {
  std::string config_path, task = "walker", model, pattern = "tripod", fallen_stance;
  std::vector<std::string> assignments;
  ScriptedRequest request;
  bool json = false;
};

// The experiment whose body is walked: the config file's, or the task kind's defaults.
Config body_config(const Options& o) {
  Config config = o.config_path.empty() ? experiment_defaults(o.task, tasks()) : load_experiment(o.config_path, tasks());
  for (const auto& a : o.assignments) config.set_from_string(a);
  if (!o.model.empty()) config.set("task.model", o.model);
  if (!o.fallen_stance.empty()) {
    if (config.task_name() == "walker3d")
      throw Error("--fallen-stance: the 3-D insect (task walker3d) stands or falls by physics");
    config.set("task.fallen_stance", o.fallen_stance);
  }
  return config;
}

void print_text(const Config& config, const ScriptedSearch& best, double duration) {
  const ScriptedWalk& walk = best.walk;
  const bool sliding = !walk.physical && best.gait.fallen_stance == FallenStance::Slide;
  std::printf("%s on %s, %g time units%s%s\n", pattern_name(best.gait.pattern), config.get_string("task.model").c_str(),
              duration, sliding ? ", planted feet slide while fallen" : "",
              best.walks > 1 ? (", best of " + std::to_string(best.walks) + " periods x duties").c_str() : "");
  if (best.diverged > 0) std::printf("%d of the walks diverged and were left out\n", best.diverged);
  std::printf("period %g  duty %g  distance %.3f  speed %.4f  %s %.1f%%  falls %d\n", best.gait.period, best.gait.duty,
              walk.distance, walk.speed, walk.physical ? "off the belly" : "stable", 100.0 * walk.stable_fraction,
              walk.falls);
  if (walk.physical) {
    const nlohmann::json r = record_json(*walk.physical, duration);
    std::printf("slip %.3f  largest roll %.1f deg, pitch %.1f deg  heading drift %.1f deg\n", r["slip"].get<double>(),
                r["max_roll_degrees"].get<double>(), r["max_pitch_degrees"].get<double>(),
                r["heading_drift_degrees"].get<double>());
  }
}

}  // namespace

Command analyze_scripted_command() {
  return {"analyze scripted",
          "Walk a body with a fixed open-loop tripod or pronk (no controller): the distance the body allows each gait",
          [](CLI::App& app) {
  auto o = std::make_shared<Options>();
  ScriptedRequest& r = o->request;
  app.add_option("--config", o->config_path,
                 "Experiment config whose body and settings are walked (a walker or walker3d config)");
  app.add_option("--task", o->task, "Without --config: walker (the planar insect) or walker3d (the 3-D insect)")
      ->check(CLI::IsMember({"walker", "walker3d"}));
  app.add_option("--set", o->assignments, "Override a config key: KEY=VALUE (repeatable), e.g. task.gravity=2");
  app.add_option("--model", o->model, "MJCF body (a shipped name such as insect.xml, or a file): task.model");
  app.add_option("--gait", o->pattern, "tripod (L1 R2 L3 against R1 L2 R3, half a cycle apart) or pronk (every leg at once)")
      ->check(CLI::IsMember({"tripod", "pronk"}));
  app.add_option("--duration", r.duration, "Time units to walk")->check(CLI::Range(0.1, 1e6));
  app.add_option("--period", r.period, "Cycle length in time units (default: the best of 1, 1.5, ... 30)")
      ->check(CLI::Range(0.01, 1e6));
  app.add_option("--duty", r.duty, "Fraction of the cycle a foot is down (default: the best of 0.05, 0.1, ... 0.95)")
      ->check(CLI::Range(0.001, 0.999));
  app.add_option("--stance-command", r.base.stance_command, "Hip command of a down leg (negative pushes the body forward)")
      ->check(CLI::Range(-1.0, 1.0));
  app.add_option("--swing-command", r.base.swing_command, "Hip command of an up leg")->check(CLI::Range(-1.0, 1.0));
  app.add_option("--fallen-stance", o->fallen_stance,
                 "Planar insect: what planted legs do while the body has fallen, hold or slide (task.fallen_stance)")
      ->check(CLI::IsMember({"hold", "slide"}));
  app.add_option("--threads", r.threads, "Walks at a time, 0 = one per core (the result does not depend on it)");
  app.add_flag("--json", o->json, "Print as JSON");
  return CommandRun([o] {
    const Config config = body_config(*o);
    ScriptedRequest request = o->request;
    request.base.pattern = parse_scripted_pattern(o->pattern);
    const ScriptedSearch best = search_scripted_gait(config, request);
    if (o->json)
      std::cout << scripted_report(config, best, request.duration).dump(2) << "\n";
    else
      print_text(config, best, request.duration);
    return 0;
  });
}};
}

}  // namespace evodyn::cli

// evodyn analyze scripted: walk a body with a fixed open-loop tripod or pronk, no controller: the
// distance a body allows each gait, for a given period and duty or the best of a grid of them.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "evodyn/analysis/scripted_gait.hpp"
#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn::cli {
namespace {

std::vector<double> grid(double lo, double hi, double step) {
  std::vector<double> values;
  // Rounded so that the printed grid points read 0.7, not 0.7000000000000001.
  for (int k = 0; lo + k * step <= hi + 1e-9; ++k) values.push_back(std::round((lo + k * step) * 1e6) / 1e6);
  return values;
}

}  // namespace

Command analyze_scripted_command() {
  return {"analyze scripted",
          "Walk a body with a fixed open-loop tripod or pronk (no controller): the distance the body allows each gait",
          [](CLI::App& app) {
  struct Options {
    std::string model = "insect.xml", pattern = "tripod", fallen_stance = "hold";
    double duration = 220.0;
    std::optional<double> period, duty;
    double stance_command = -1.0, swing_command = 1.0;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  app.add_option("--model", o->model, "MJCF body (a shipped name such as insect.xml, or a file)");
  app.add_option("--gait", o->pattern, "tripod (L1 R2 L3 against R1 L2 R3, half a cycle apart) or pronk (every leg at once)")
      ->check(CLI::IsMember({"tripod", "pronk"}));
  app.add_option("--duration", o->duration, "Time units to walk")->check(CLI::Range(0.1, 1e6));
  app.add_option("--period", o->period, "Cycle length in time units (default: the best of 1, 1.5, ... 30)")
      ->check(CLI::Range(0.01, 1e6));
  app.add_option("--duty", o->duty, "Fraction of the cycle a foot is down (default: the best of 0.05, 0.1, ... 0.95)")
      ->check(CLI::Range(0.001, 0.999));
  app.add_option("--stance-command", o->stance_command, "Hip command of a down leg (negative pushes the body forward)")
      ->check(CLI::Range(-1.0, 1.0));
  app.add_option("--swing-command", o->swing_command, "Hip command of an up leg")->check(CLI::Range(-1.0, 1.0));
  app.add_option("--fallen-stance", o->fallen_stance,
                 "What planted legs do while the body has fallen: hold or slide (task.fallen_stance)")
      ->check(CLI::IsMember({"hold", "slide"}));
  app.add_flag("--json", o->json, "Print as JSON");
  return CommandRun([o] {
    const auto model = shared_model(o->model);
    const InsectLayout layout = InsectLayout::from_model(model.get(), o->model);
    ScriptedGait base{.pattern = parse_scripted_pattern(o->pattern),
                      .stance_command = o->stance_command,
                      .swing_command = o->swing_command,
                      .fallen_stance = parse_fallen_stance(o->fallen_stance)};
    const std::vector<double> periods = o->period ? std::vector<double>{*o->period} : grid(1.0, 30.0, 0.5);
    const std::vector<double> duties = o->duty ? std::vector<double>{*o->duty} : grid(0.05, 0.95, 0.05);
    const ScriptedSearch best = best_scripted_gait(model.get(), layout, base, o->duration, periods, duties);
    if (o->json) {
      nlohmann::json j = scripted_to_json(best.gait, best.walk);
      j["model"] = o->model;
      j["duration"] = o->duration;
      j["grid_points"] = best.walks;
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf("%s on %s, %g time units%s%s\n", pattern_name(best.gait.pattern), o->model.c_str(), o->duration,
                  best.gait.fallen_stance == FallenStance::Slide ? ", planted feet slide while fallen" : "",
                  best.walks > 1 ? (", best of " + std::to_string(best.walks) + " periods x duties").c_str() : "");
      std::printf("period %g  duty %g  distance %.3f  speed %.4f  stable %.1f%%  falls %d\n", best.gait.period,
                  best.gait.duty, best.walk.distance, best.walk.speed, 100.0 * best.walk.stable_fraction,
                  best.walk.falls);
    }
    return 0;
  });
}};
}

}  // namespace evodyn::cli

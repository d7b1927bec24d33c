// evodyn analyze gait: walk a saved walker (or leg) genome and report its gait: speed,
// stepping frequency, duty factor, phases relative to L1, the tripod verdict and the
// distance from the best-fitting tripod of the first walk, and with --walks N how often
// N walks from fresh starts were stable tripods.
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "evodyn/analysis/gait.hpp"
#include "evodyn/analysis/gait_tally.hpp"
#include "evodyn/tasks/walker/trace.hpp"

namespace evodyn::cli {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void print_table(const GaitSummary& s) {
  std::cout << "window          " << fixed(s.start_time, 1) << " .. " << fixed(s.end_time, 1) << "\n"
            << "speed           " << fixed(s.speed, 4) << "\n"
            << "step frequency  " << fixed(s.step_frequency, 4) << " per time unit\n"
            << "duty factor     " << fixed(s.duty_factor, 3) << "\n"
            << "tripod          " << (s.tripod ? (*s.tripod ? "yes" : "no") : "n/a (not six legs)")
            << "  (tolerance " << s.tripod_tolerance << " cycle)\n";
  if (s.tripod_deviation)
    std::cout << "tripod deviation " << fixed(*s.tripod_deviation, 3) << " cycle from the best-fitting tripod\n";
  if (s.in_phase_deviation)
    std::cout << "in-phase deviation " << fixed(*s.in_phase_deviation, 3)
              << " cycle from every leg swinging at once (pronking)\n";
  if (s.stable_fraction)
    std::cout << "stable          " << fixed(100.0 * *s.stable_fraction, 1) << "% of the time, " << *s.falls
              << " falls\n";
  std::cout << "\nleg  onsets  frequency  duty   phase  spread\n";
  for (const auto& leg : s.legs) {
    std::printf("%-4s %6d  %9.4f  %5.3f  %5s  %6s\n", leg.label.c_str(), leg.swing_onsets, leg.step_frequency,
                leg.duty_factor, leg.phase ? fixed(*leg.phase, 3).c_str() : "-",
                leg.phase_spread ? fixed(*leg.phase_spread, 3).c_str() : "-");
  }
  std::fflush(stdout);
}

void print_tally(const GaitTally& t) {
  std::cout << "\n" << t.walks << " walks from fresh starts:\n"
            << "  stable tripod in " << t.stable_tripods << ", tripod in " << t.tripods << ", all legs in phase in "
            << t.in_phase << ", no falls in " << t.without_falls << "\n"
            << "  speed " << fixed(t.speed_mean, 4) << " (" << fixed(t.speed_min, 4) << " .. " << fixed(t.speed_max, 4)
            << ")";
  if (t.with_tripod_deviation > 0)
    std::cout << "; tripod deviation " << fixed(t.tripod_deviation_mean, 3) << " (max "
              << fixed(t.tripod_deviation_max, 3) << ")";
  std::cout << "\n";
}

}  // namespace

Command analyze_gait_command() {
  return {"analyze gait", "Walk a walker genome and report speed, stepping, phases and the tripod verdict", [](CLI::App& app) {
  struct Options {
    GenomeOptions genome;
    std::string diagram;
    double duration = 0.0;
    std::optional<double> transient;
    double tolerance = 0.1;
    std::uint64_t seed = 1;
    int walks = 1;
    bool lesion = false, json = false;
  };
  auto o = std::make_shared<Options>();
  o->genome.add_to(app, "Walk another body: an MJCF file (e.g. from `evodyn body`)");
  app.add_option("--duration", o->duration, "Time units to walk (default: the genome's task.duration)");
  app.add_option("--transient", o->transient, "Time units skipped before the gait is measured (default: a quarter of the walk)");
  app.add_option("--tolerance", o->tolerance, "Tripod tolerance, in cycles");
  app.add_option("--seed", o->seed, "Seed of the start (leg angles, neuron states)");
  app.add_option("--walks", o->walks, "Walk N times from fresh starts: the first is reported, all N are tallied (stable tripods, falls, speed)")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--lesion", o->lesion, "Remove the leg-angle sensors");
  app.add_option("--diagram", o->diagram, "Also draw the gait diagram (Fig. 13) into this PNG");
  app.add_flag("--json", o->json, "Print as JSON");
  return CommandRun([o] {
    GenomeRecord genome = o->genome.read();
    const std::string& task = genome.config.task_name();
    if (task != "walker" && task != "leg")
      throw Error(o->genome.path + ": a '" + task + "' genome; gait analysis needs a walker or leg genome");
    o->genome.apply_overrides(genome.config);
    const auto model = load_walker_model(genome.config);
    const double duration = o->duration > 0.0 ? o->duration : genome.config.get_double("task.duration");

    // Walk k draws from the stream of `evodyn replay --seed S`'s walk k, so both show the same walks.
    const GaitOptions options{.transient = o->transient.value_or(0.25 * duration), .tripod_tolerance = o->tolerance};
    std::vector<GaitSummary> summaries;
    std::optional<WalkTrace> first;
    for (int k = 0; k < o->walks; ++k) {
      Rng rng(stream_seed(o->seed, 0, static_cast<std::uint64_t>(k)));
      WalkTrace walk = trace_walk(*model, genome.parameters, rng, o->lesion, duration);
      summaries.push_back(analyze_gait(walk.gait, options));
      if (k == 0) first = std::move(walk);
    }
    const WalkTrace& walk = *first;
    const GaitSummary& summary = summaries.front();
    if (!o->diagram.empty())
      save_gait_diagram(walk.gait, o->diagram, std::string(walk.sensors ? "with" : "without") + " sensors");

    if (o->json) {
      nlohmann::json j = gait_to_json(summary);
      j["genome"] = o->genome.path;
      j["model"] = genome.config.get_string("task.model");
      j["seed"] = o->seed;
      j["duration"] = duration;
      j["transient"] = options.transient;
      j["sensors"] = walk.sensors;
      j["distance"] = walk.distance;
      if (o->walks > 1) j["walks"] = tally_to_json(tally_gaits(summaries));
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "genome          " << o->genome.path << "\nsensors         " << (walk.sensors ? "on" : "off")
                << "\ndistance        " << fixed(walk.distance, 3) << " in " << duration << " time units\n";
      print_table(summary);
      if (o->walks > 1) print_tally(tally_gaits(summaries));
    }
    return 0;
  });
}};
}

}  // namespace evodyn::cli

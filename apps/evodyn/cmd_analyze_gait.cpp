// evodyn analyze gait: walk a saved walker, walker3d or leg genome and report its gait: speed,
// stepping frequency, duty factor, phases relative to L1, the tripod verdict and the
// distance from the best-fitting tripod of the first walk, and with --walks N how often
// N walks from fresh starts were stable tripods.
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "evodyn/analysis/gait_walks.hpp"
#include "evodyn/analysis/gait_tally.hpp"
#include "evodyn/config/json_text.hpp"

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

// What one walk of `analyze gait` needs, the same on every rank of an MPI job: the genome file
// and its overrides, and how to walk and judge it.
struct WalkRequest {
  GenomeOptions genome;
  std::uint64_t seed = 1;
  bool lesion = false;
  double duration = 0.0;  // 0: the genome's task.duration
  std::optional<double> transient;
  double tolerance = 0.1;

  nlohmann::json to_json() const {
    return {{"genome", genome.path}, {"model", genome.model}, {"task", genome.task}, {"set", genome.assignments}, {"seed", seed},
            {"lesion", lesion}, {"duration", duration}, {"transient", transient ? nlohmann::json(*transient) : nullptr},
            {"tolerance", tolerance}};
  }
  static WalkRequest from_json(const nlohmann::json& j) {
    WalkRequest r;
    r.genome.path = j.at("genome").get<std::string>();
    r.genome.model = j.at("model").get<std::string>();
    r.genome.task = j.at("task").get<std::string>();
    r.genome.assignments = j.at("set").get<std::vector<std::string>>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.lesion = j.at("lesion").get<bool>();
    r.duration = j.at("duration").get<double>();
    if (!j.at("transient").is_null()) r.transient = j.at("transient").get<double>();
    r.tolerance = j.at("tolerance").get<double>();
    return r;
  }
};

GaitWalks load_walks(const WalkRequest& r) {
  return GaitWalks(r.genome.read(), r.genome.path,
                   {.seed = r.seed, .lesion = r.lesion, .duration = r.duration, .transient = r.transient,
                    .tolerance = r.tolerance},
                   [&r](Config& config) { r.genome.apply_overrides(config); });
}

}  // namespace

std::string gait_walk_job(const std::string& request, std::uint64_t index) {
  // A worker rank walks chunk after chunk of one request: the genome and body are read once.
  static std::optional<std::pair<std::string, GaitWalks>> loaded;
  if (!loaded || loaded->first != request)
    loaded.emplace(request, load_walks(WalkRequest::from_json(parse_json_text(request, "a gait request: "))));
  const GaitWalks& walks = loaded->second;
  // Index k is walk k + 1: rank 0 walks the first itself, for its trace.
  return gait_to_json(walks.analyze(walks.walk(index + 1))).dump();
}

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
    const WalkRequest request{o->genome, o->seed, o->lesion, o->duration, o->transient, o->tolerance};
    const GaitWalks walks = load_walks(request);
    const GaitWalk walk = walks.walk(0);
    // The other walks spread over the ranks of an MPI job, if there is one; all N are tallied.
    std::vector<GaitSummary> summaries = {walks.analyze(walk)};
    if (o->walks > 1) {
      const auto others = static_cast<std::uint64_t>(o->walks - 1);
      const std::vector<std::string> texts = run_job("gait walk", request.to_json().dump(), others);
      for (std::size_t k = 0; k < texts.size(); ++k)
        summaries.push_back(gait_from_json(nlohmann::json::parse(texts[k]), "walk " + std::to_string(k + 1)));
    }
    const GaitSummary& summary = summaries.front();
    if (!o->diagram.empty())
      save_gait_diagram(walk.gait, o->diagram, std::string(walk.sensors ? "with" : "without") + " sensors");

    if (o->json) {
      std::cout << walks.report(walk, summaries).dump(2) << "\n";
    } else {
      std::cout << "genome          " << o->genome.path << "\nsensors         " << (walk.sensors ? "on" : "off")
                << "\ndistance        " << fixed(walk.distance, 3) << " in " << walks.duration() << " time units\n";
      print_table(summary);
      if (o->walks > 1) print_tally(tally_gaits(summaries));
    }
    return 0;
  });
}};
}

}  // namespace evodyn::cli

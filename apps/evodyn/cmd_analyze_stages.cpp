// evodyn analyze stages: the evolutionary stages a walker or leg run passed through, from the
// behaviour of each generation's best genome (the run's lineage), walked from fresh starts.
#include <cstdio>
#include <iostream>
#include <map>

#include "command.hpp"
#include "evodyn/analysis/evolutionary_stages.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/run/checkpoint.hpp"

namespace evodyn::cli {
namespace {

// The error curve with each analysed generation's best as a point coloured by its stage.
void draw_stages(const std::filesystem::path& path, const std::vector<GenerationWalks>& generations, bool hexapod,
                 const std::string& title) {
  static const std::map<std::string, std::string> kColours = {
      {"push", "#7f7f7f"},   {"falling", "#d62728"},  {"stepping", "#d62728"},   {"stable", "#ff7f0e"},
      {"tripod", "#2ca02c"}, {"fine-tuned", "#2ca02c"}, {kPronkStage, "#9467bd"}};
  Figure f;
  f.title = title;
  f.xlabel = "generation";
  f.ylabel = "error of the generation's best";
  f.log_y = true;
  const auto names = stage_labels(hexapod);
  for (std::size_t s = 0; s < names.size(); ++s) {
    Series points{names[s], {}, {}, "points", kColours.at(names[s])};
    for (const auto& g : generations)
      if (g.stage == names[s] && g.error > 0) {
        points.x.push_back(static_cast<double>(g.generation));
        points.y.push_back(g.error);
      }
    if (!points.x.empty()) f.series.push_back(std::move(points));
  }
  save_png(path, f);
}

void print_table(const std::vector<GenerationWalks>& generations, const nlohmann::json& summary, bool hexapod) {
  std::cout << "generation  error         stage       onsets/leg  falling walks  stable tripods  in phase  speed\n";
  for (const auto& g : generations)
    std::printf("%10lld  %-12.6g  %-10s  %10.2f  %6d of %-4d  %14d  %8d  %5.3f\n", static_cast<long long>(g.generation),
                g.error, g.stage.c_str(), g.swing_onsets, g.walks_with_falls, g.walks, g.stable_tripods, g.in_phase,
                g.speed);
  std::cout << "\nfirst generation in each stage:";
  for (const auto& stage : stage_labels(hexapod)) {
    const nlohmann::json& generation = summary["first"][stage];
    std::cout << "  " << stage << " " << (generation.is_null() ? "never" : generation.dump());
  }
  std::cout << "\nthe stages appear in the paper's order: " << (summary["in_order"].get<bool>() ? "yes" : "no") << "\n";
}

}  // namespace

Command analyze_stages_command() {
  return {"analyze stages", "Walker or leg run: the evolutionary stages, from each generation's best genome walked", [](CLI::App& app) {
  struct Options {
    std::string run, figure;
    int walks = 3, every = 1;
    double duration = 0.0;
    std::uint64_t seed = 1;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  app.add_option("--run", o->run, "A run folder (its checkpoint holds the lineage: each generation's best)")->required();
  app.add_option("--walks", o->walks, "Walks from fresh starts per generation")->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--every", o->every, "Analyse every Nth generation (and always the last)")->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--duration", o->duration, "Time units per walk (default: the run's task.duration)");
  app.add_option("--seed", o->seed, "Seed of the starts (leg angles, neuron states)")->capture_default_str();
  app.add_option("--figure", o->figure, "Draw the error curve coloured by stage into this PNG");
  app.add_flag("--json", o->json, "Print as JSON");
  return CommandRun([o] {
    const std::filesystem::path source = std::filesystem::path(o->run) / "checkpoint.json";
    const Checkpoint checkpoint = read_checkpoint(source);
    const Config config = experiment_from_json(checkpoint.config, source.string(), tasks());
    if (checkpoint.lineage.empty())
      throw Error(source.string() + ": no lineage (a run made before evodyn kept each generation's best)");
    GenomeRecord genome{.config = config};
    for (const auto& spec : find_task_kind(tasks(), config.task_name()).parameters(config))
      genome.names.push_back(spec.name);
    const GaitWalkSettings settings{.seed = o->seed, .duration = o->duration};
    std::vector<GenerationWalks> generations;
    for (std::size_t k = 0; k < checkpoint.lineage.size(); ++k) {
      const LineageEntry& entry = checkpoint.lineage[k];
      if (entry.generation % o->every != 0 && k + 1 != checkpoint.lineage.size()) continue;
      if (entry.parameters.size() != genome.names.size())
        throw Error(source.string() + ": lineage generation " + std::to_string(entry.generation) + " has " +
                    std::to_string(entry.parameters.size()) + " parameters, the task " +
                    std::to_string(genome.names.size()));
      genome.parameters = entry.parameters;
      const GaitWalks walks(genome, source.string(), settings);
      generations.push_back(walk_generation(walks, entry.generation, entry.error, o->walks));
    }
    const bool hexapod = config.task_name() != "leg";
    assign_stages(generations, hexapod);
    nlohmann::json summary = stages_to_json(generations, hexapod);
    if (!o->figure.empty())
      draw_stages(o->figure, generations, hexapod, "Evolutionary stages of " + o->run);
    if (o->json) {
      summary["run"] = o->run;
      summary["task"] = config.task_name();
      summary["walks"] = o->walks;
      std::cout << summary.dump(2) << "\n";
    } else {
      print_table(generations, summary, hexapod);
    }
    return 0;
  });
}};
}

}  // namespace evodyn::cli

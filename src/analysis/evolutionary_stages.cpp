#include "evodyn/analysis/evolutionary_stages.hpp"

#include <algorithm>

namespace evodyn {

GenerationWalks walk_generation(const GaitWalks& genome, std::int64_t generation, double error, int walks) {
  GenerationWalks g;
  g.generation = generation;
  g.error = error;
  g.walks = walks;
  for (int k = 0; k < walks; ++k) {
    const GaitWalk trace = genome.walk(static_cast<std::uint64_t>(k));
    const GaitSummary s = genome.analyze(trace);
    double onsets = 0.0;
    for (const auto& leg : s.legs) onsets += leg.swing_onsets;
    g.swing_onsets += onsets / static_cast<double>(s.legs.size()) / walks;
    const bool fell = s.falls.value_or(0) > 0;
    g.walks_with_falls += fell;
    g.stable_tripods += !fell && s.tripod.value_or(false);
    g.in_phase += s.in_phase_deviation && *s.in_phase_deviation <= s.tripod_tolerance;
    g.speed += s.speed / walks;
    g.distance += trace.distance / walks;
  }
  return g;
}

std::vector<std::string> stage_names(bool hexapod) {
  if (hexapod) return {"push", "falling", "stable", "tripod"};
  return {"push", "stepping", "fine-tuned"};
}

std::vector<std::string> stage_labels(bool hexapod) {
  auto labels = stage_names(hexapod);
  if (hexapod) labels.push_back(kPronkStage);
  return labels;
}

void assign_stages(std::vector<GenerationWalks>& generations, bool hexapod, const StageRules& rules) {
  if (generations.empty()) return;
  const double final_distance = generations.back().distance;
  for (auto& g : generations) {
    const bool steps = g.swing_onsets >= rules.stepping_onsets;
    auto majority = [&](int count) { return 2 * count > g.walks; };
    if (!steps)
      g.stage = "push";
    else if (hexapod)
      g.stage = majority(g.stable_tripods)          ? "tripod"
                : majority(g.in_phase)              ? kPronkStage
                : 2 * g.walks_with_falls >= g.walks ? "falling"
                                                    : "stable";
    else
      g.stage = g.distance >= rules.final_share * final_distance ? "fine-tuned" : "stepping";
  }
}

nlohmann::json stages_to_json(const std::vector<GenerationWalks>& generations, bool hexapod) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& g : generations)
    rows.push_back({{"generation", g.generation}, {"error", g.error}, {"stage", g.stage}, {"walks", g.walks},
                    {"swing_onsets_per_leg", g.swing_onsets}, {"walks_with_falls", g.walks_with_falls},
                    {"stable_tripods", g.stable_tripods}, {"in_phase", g.in_phase}, {"speed", g.speed},
                    {"distance", g.distance}});
  nlohmann::json first = nlohmann::json::object();
  std::vector<std::int64_t> firsts;
  const auto paper = stage_names(hexapod);
  for (const auto& name : stage_labels(hexapod)) {
    const auto reached = std::find_if(generations.begin(), generations.end(),
                                      [&](const GenerationWalks& g) { return g.stage == name; });
    first[name] = reached == generations.end() ? nlohmann::json() : nlohmann::json(reached->generation);
    if (reached != generations.end() && std::find(paper.begin(), paper.end(), name) != paper.end())
      firsts.push_back(reached->generation);
  }
  // In order: every stage reached, each first seen no earlier than the one before it.
  const bool in_order = firsts.size() == paper.size() && std::is_sorted(firsts.begin(), firsts.end());
  return {{"generations", rows}, {"first", first}, {"in_order", in_order}};
}

}  // namespace evodyn

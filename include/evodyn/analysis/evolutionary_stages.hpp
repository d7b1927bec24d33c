#pragma once
// The stages a walker run passed through, told apart by what each generation's best genome does
// when walked from fresh starts, not by bands of its error curve.
//
// Hexapod (section 5.3: "planting all six feet and pushing until they fell", then legs swinging
// "in an uncoordinated fashion" that "fell often", then "statically stable gaits" poorly
// coordinated, then the tripod):
//   push     no leg steps: fewer than `stepping_onsets` swing onsets per leg in a walk's window;
//   falling  it steps, and at least half of its walks fall;
//   stable   it steps, most walks never fall, but most are not stable tripods;
//   tripod   most walks are statically stable tripods.
// Besides them, off the paper's path: "pronk", a hexapod that steps with every leg swinging at
// once in most walks (it falls at each swing and is stuck there: evodyn's acceptance runs found
// it often), told apart so that a run's lock-in generation shows.
// Single leg (section 5.2, claim 13: it "planted" its foot and "pushed", then stepped
// rhythmically but suboptimally, then was "fine-tuned"):
//   push        no stepping;
//   stepping    it steps;
//   fine-tuned  it steps and goes at least `final_share` of the distance of the run's last
//               analysed generation.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evodyn/analysis/gait_walks.hpp"

namespace evodyn {

struct StageRules {
  double stepping_onsets = 2.0;  // swing onsets per leg in the window for a walk to count as stepping
  double final_share = 0.9;      // of the last generation's distance: the single leg's fine-tuned stage
};

// What one generation's best did over its walks.
struct GenerationWalks {
  std::int64_t generation = 0;
  double error = 0.0;           // its single draw in evolution
  int walks = 0;
  double swing_onsets = 0.0;    // per leg and walk, after the transient
  int walks_with_falls = 0;
  int stable_tripods = 0;
  int in_phase = 0;             // every leg swinging at once (pronking)
  double speed = 0.0;           // mean over walks
  double distance = 0.0;        // mean over walks
  std::string stage;            // set by assign_stages
};

// Walks `genome` `walks` times (walk k as `evodyn analyze gait --walks` walks it).
GenerationWalks walk_generation(const GaitWalks& genome, std::int64_t generation, double error, int walks);

// Sets each generation's stage; `hexapod` picks the four hexapod stages, else the leg's three.
void assign_stages(std::vector<GenerationWalks>& generations, bool hexapod, const StageRules& rules = {});

inline constexpr const char* kPronkStage = "pronk";

// The paper's stages in their order for this kind of body.
std::vector<std::string> stage_names(bool hexapod);
// Those and, for the hexapod, the pronk: every label assign_stages gives.
std::vector<std::string> stage_labels(bool hexapod);

// Every generation's numbers and stage; "first": the first generation with each label (null when
// never reached); "in_order": whether the paper's stages first appear in the paper's order.
nlohmann::json stages_to_json(const std::vector<GenerationWalks>& generations, bool hexapod);

}  // namespace evodyn

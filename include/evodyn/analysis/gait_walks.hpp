#pragma once
// `evodyn analyze gait`: a walker, walker3d or leg genome walked from fresh starts, walk k
// drawing from the stream of `evodyn replay --seed S`'s walk k, so both show the same walks; the
// first walk's gait and, over several, their tally, as the JSON it prints. Which process walks
// which walk is the caller's (the CLI spreads them over MPI ranks). On the 3-D insect a foot is
// down when its controller holds it down, and a fall is the belly on the floor.
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "evodyn/analysis/gait.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/tasks/walker/trace.hpp"
#include "evodyn/tasks/walker3d/task.hpp"

namespace evodyn {

struct GaitWalkSettings {
  std::uint64_t seed = 1;  // of the starts (leg angles, neuron states)
  bool lesion = false;     // remove the leg-angle sensors
  double duration = 0.0;   // 0: the genome's task.duration
  std::optional<double> transient;  // unset: a quarter of the walk
  double tolerance = 0.1;  // tripod tolerance, in cycles
};

// What the analysis reads of one walk, on either body.
struct GaitWalk {
  GaitTrace gait;
  bool sensors = true;
  double distance = 0.0;  // along the start heading on the 3-D insect
};

// The genome, its body and the walk's settings, loaded once per process.
class GaitWalks {
 public:
  // Throws Error naming `source` when the genome is not a walker, walker3d or leg genome; `overrides`
  // (the CLI's --set, --model) are applied to its config after that check.
  GaitWalks(GenomeRecord genome, const std::string& source, const GaitWalkSettings& settings,
            const std::function<void(Config&)>& overrides = {});

  GaitWalk walk(std::uint64_t k) const;
  GaitSummary analyze(const GaitWalk& walk) const { return analyze_gait(walk.gait, options_); }

  // The first walk's gait with the walk's settings; "walks" tallies `summaries` (the first
  // walk's included) when there are more than one.
  nlohmann::json report(const GaitWalk& first, std::span<const GaitSummary> summaries) const;

  const GenomeRecord& genome() const { return genome_; }
  double duration() const { return duration_; }

 private:
  GenomeRecord genome_;
  std::string source_;
  GaitWalkSettings settings_;
  std::shared_ptr<const WalkerModel> planar_;      // one of the two is set
  std::shared_ptr<const Walker3dModel> physical_;
  double duration_ = 0.0;
  GaitOptions options_;
};

}  // namespace evodyn

#include <algorithm>
#include <cmath>
#include <numbers>

#include "evodyn/tasks/chemotaxis/task.hpp"

#include "evodyn/body/chemotaxis_features.hpp"

namespace evodyn {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

void declare_keys(Schema& s) {
  using T = ValueType;
  constexpr double inf = std::numeric_limits<double>::infinity();
  s.add({"task.model", T::String, std::string("chemotaxis.xml"),
         "MJCF world (arena, patch, body, sensor and motor sites); a bare name is looked up in mjcf/"});
  s.add({"task.architecture", T::String, std::string("bilateral6"),
         "bilateral6: 2 sensory, 2 motor, 2 inter, bilaterally symmetric (24 parameters); single5 / single6: "
         "one midline sensor, 2 motor, 2 or 3 inter, fully free (35 / 48 parameters)",
         -inf, inf, {"bilateral6", "single5", "single6"}});
  s.add({"task.duration", T::Double, 100.0, "Time units each trial runs before the distance is taken", 0.1, 1e6});
  s.add({"task.duration_jitter", T::Double, 0.25,
         "Evolution only: each trial's length is drawn uniformly from duration * [1 - jitter, 1 + jitter], so an "
         "agent that merely passes the patch at one instant does not score; `evodyn score` and the analyses use the "
         "fixed duration", 0, 0.9, {}, Value{0.0}});
  s.add({"task.starts", T::DoubleList, std::vector<double>{},
         "Explicit trial starts [[x, y, heading_degrees], ...] in px; empty: the diagonal starts below"});
  s.add({"task.start_count", T::Int, std::int64_t{8}, "Number of generated starts (evenly spaced in angle from 45 degrees)", 1, 1000});
  s.add({"task.start_distance", T::DoubleList, std::vector<double>{0.85, 0.3},
         "Distances of the generated starts from the arena centre, as fractions of the half-diagonal; start k "
         "takes entry k mod n, so [0.85, 0.3] puts starts near the corners and close in on the axes (a start "
         "beyond the arena is clamped inside)", 0, 1.5});
  s.add({"task.start_heading_offset", T::Double, 20.0,
         "Degrees between the first generated start's heading and the direction of the patch; each next start "
         "turns a further 360 / start_count degrees, so the starts face the patch from every side", -360, 360});
  s.add({"task.neuron_state_range", T::DoubleList, std::vector<double>{-1.0, 1.0},
         "Initial neuron states are drawn uniformly from [lo, hi] each trial"});
  s.add({"task.sensor_transform", T::String, std::string("log"),
         "Sensory neuron input: log = gain * (1 + log10(I) / decades), linear = gain * I", -inf, inf, {"log", "linear"}});
  s.add({"task.sensor_gain", T::Double, 20.0, "Gain of the sensor transform", 0, 1e6});
  s.add({"task.field_decades", T::Double, 5.0,
         "Orders of magnitude the chemical intensity falls from the patch centre to the farthest corner", 0.1, 12});
  s.add({"task.success_radius", T::Double, 20.0,
         "Analyses: a trial succeeds when it ends within this distance (px) of the patch centre", 0, inf});
  BodyGenes::declare_keys(s, chemotaxis_feature_table());
}

}  // namespace

std::vector<ChemotaxisStart> chemotaxis_starts(const Config& config, const ChemotaxisArena& arena) {
  std::vector<ChemotaxisStart> starts;
  const auto& explicit_starts = config.get_list("task.starts");
  if (!explicit_starts.empty()) {
    if (explicit_starts.size() % 3 != 0)
      throw Error(config.source() + ": task.starts: must be a list of [x, y, heading_degrees] triples");
    for (std::size_t i = 0; i < explicit_starts.size(); i += 3)
      starts.push_back({explicit_starts[i], explicit_starts[i + 1], explicit_starts[i + 2] * kDegree});
    return starts;
  }
  const auto count = config.get_int("task.start_count");
  const auto& fractions = config.get_list("task.start_distance");
  if (fractions.empty()) throw Error(config.source() + ": task.start_distance: must list at least one fraction");
  const double half_diagonal = arena.half_width * std::numbers::sqrt2;
  const double offset = config.get_double("task.start_heading_offset") * kDegree;
  const double limit = arena.limit();
  for (std::int64_t k = 0; k < count; ++k) {
    const double angle = std::numbers::pi / 4 + 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(count);
    const double reach = fractions[static_cast<std::size_t>(k) % fractions.size()] * half_diagonal;
    ChemotaxisStart start{std::clamp(reach * std::cos(angle), -limit, limit),
                          std::clamp(reach * std::sin(angle), -limit, limit), 0.0};
    const double toward_patch = std::atan2(arena.patch_y - start.y, arena.patch_x - start.x);
    start.heading = toward_patch + offset + 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(count);
    starts.push_back(start);
  }
  return starts;
}

void ChemotaxisModel::draw_states(Rng& rng, std::span<double> states) const {
  for (double& s : states) s = rng.uniform(state_lo_, state_hi_);
}

ChemotaxisStart ChemotaxisModel::random_start(Rng& rng) const {
  const double limit = arena_.limit();
  ChemotaxisStart start;
  start.x = rng.uniform(-limit, limit);
  start.y = rng.uniform(-limit, limit);
  start.heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
  return start;
}

int ChemotaxisModel::trial_steps(Rng& rng) const {
  if (jitter_ == 0.0) return steps_;
  return std::max(1, static_cast<int>(std::lround(steps_ * (1.0 + jitter_ * rng.uniform(-1.0, 1.0)))));
}

std::string ChemotaxisModel::fingerprint() const {
  Fingerprint f;
  add_model(f, model_.get());
  // The template is the body above; what the genes vary of it is the declaration. Without genes
  // the fingerprint is the one runs saved before body genes carry.
  if (bodies_) bodies_->genes().add_to(f);
  return f.hex();
}

std::string ChemotaxisModel::progress_note() const {
  return bodies_ ? note_.next(bodies_->counts()) : std::string();
}

double ChemotaxisModel::worst_error() const {
  const double dx = arena_.limit() + std::abs(arena_.patch_x), dy = arena_.limit() + std::abs(arena_.patch_y);
  return dx * dx + dy * dy;
}

std::unique_ptr<Episode> ChemotaxisModel::start_episode() const { return std::make_unique<ChemotaxisEpisode>(*this); }

ChemotaxisEpisode::ChemotaxisEpisode(const ChemotaxisModel& model)
    : model_(model), agent_(model), states_(model.layout().neurons) {}

double ChemotaxisEpisode::run_trial(const ChemotaxisStart& start, Rng& rng, int steps, StepObserver* observer) {
  model_.draw_states(rng, states_);
  agent_.reset(start, states_);
  const double dt = agent_.dt();
  for (int s = 1; s <= steps; ++s) {
    agent_.step();
    if (observer) agent_.show(*observer, s * dt);
  }
  agent_.check_finite();
  return agent_.distance_to_patch();
}

double ChemotaxisEpisode::evaluate(std::span<const double> params, Rng& rng) {
  agent_.set_parameters(params);
  double sum = 0.0;
  for (const auto& start : model_.starts()) {
    const double d = run_trial(start, rng, model_.trial_steps(rng), nullptr);
    sum += d * d;
  }
  return sum / static_cast<double>(model_.starts().size());
}

void ChemotaxisEpisode::play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) {
  const auto& starts = model_.starts();
  if (trial < 0 || trial >= static_cast<int>(starts.size()))
    throw Error("chemotaxis: trial " + std::to_string(trial) + " does not exist (the task has " +
                std::to_string(starts.size()) + " starts)");
  agent_.set_parameters(params);
  // The same draws as evaluate() makes for this trial: skip the earlier trials' states.
  for (int t = 0; t < trial; ++t) {
    model_.trial_steps(rng);
    model_.draw_states(rng, states_);
  }
  run_trial(starts[trial], rng, model_.trial_steps(rng), &observer);
}

std::vector<ParamSpec> chemotaxis_task_parameters(const Config& config) {
  auto specs = chemotaxis_parameters(parse_chemotaxis_architecture(config.get_string("task.architecture")));
  const auto genes = BodyGenes::from_config(config, chemotaxis_feature_table()).parameters();
  specs.insert(specs.end(), genes.begin(), genes.end());
  return specs;
}

TaskKind chemotaxis_task_kind() {
  return TaskKind{"chemotaxis", "Find and stay at a food patch by its chemical signal (section 3)", declare_keys,
                  chemotaxis_task_parameters,
                  [](const Config& config) -> TaskModelPtr { return std::make_shared<ChemotaxisModel>(config); }};
}

}  // namespace evodyn

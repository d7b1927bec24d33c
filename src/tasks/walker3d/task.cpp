#include "evodyn/tasks/walker3d/task.hpp"

#include <cmath>

#include "evodyn/base/fingerprint.hpp"

namespace evodyn {
namespace {

void declare_keys(Schema& s) {
  using T = ValueType;
  s.add({"task.model", T::String, std::string("insect3d.xml"),
         "MJCF body (naming convention at the top of mjcf/insect3d.xml)"});
  declare_walk_keys(s);
  s.add({"task.gravity", T::Double, 5.0,
         "Downward gravity, length units per time unit squared (5: the hips hold the body; real-insect gravity in "
         "these units, about 98, flattens it)", 0, 1000});
  s.add({"task.mujoco_timestep", T::Double, 0.0,
         "MuJoCo timestep, time units (0: the model's option timestep); not the planar task.timestep, which is also its network's step", 0, 0.1});
  s.add({"task.control_step", T::Double, 0.1,
         "Time units per network step and command; a whole number of MuJoCo timesteps", 0.001, 1});
  s.add({"task.min_double_stance", T::Double, 0.3,
         "A foot the controller lifts stays down, its hip idle, until every foot it holds down has touched the "
         "floor this long (time units; 0: lift at once, the planar rule)", 0, 10});
  s.add({"task.settle", T::Double, 1.0, "Time units the body stands on all feet before a trial's clock starts", 0, 100});
}

std::vector<ParamSpec> walker3d_parameters() {
  std::vector<ParamSpec> specs = leg_controller_parameters();
  const auto coupling = coupling_parameters();
  specs.insert(specs.end(), coupling.begin(), coupling.end());
  return specs;
}

// The body as the settings make it: the file's, with their gravity and timestep.
SharedModel body_with(const Walker3dSettings& settings) {
  ModelPtr model = copy_model(shared_model(settings.model).get());
  model->opt.gravity[0] = model->opt.gravity[1] = 0.0;
  model->opt.gravity[2] = -settings.gravity;
  if (settings.timestep > 0) model->opt.timestep = settings.timestep;
  return SharedModel(std::move(model));
}

}  // namespace

Walker3dSettings Walker3dSettings::from_config(const Config& config) {
  Walker3dSettings s;
  static_cast<WalkSettings&>(s) = WalkSettings::from_config(config);
  s.model = config.get_string("task.model");
  s.gravity = config.get_double("task.gravity");
  s.timestep = config.get_double("task.mujoco_timestep");
  s.control_step = config.get_double("task.control_step");
  s.min_double_stance = config.get_double("task.min_double_stance");
  s.settle = config.get_double("task.settle");
  return s;
}

Walker3dModel::Walker3dModel(const Config& config)
    : settings_(Walker3dSettings::from_config(config)),
      specs_(walker3d_parameters()),
      model_(body_with(settings_)),
      layout_(Insect3dLayout::from_model(model_.get(), settings_.model)) {
  const double substeps = settings_.control_step / model_->opt.timestep;
  if (substeps < 1 - 1e-9 || std::abs(substeps - std::round(substeps)) > 1e-6)
    throw Error(config.source() + ": task.control_step: " + std::to_string(settings_.control_step) +
                " must be a whole number of MuJoCo timesteps (" + std::to_string(model_->opt.timestep) + ")");
}

double Walker3dModel::worst_error() const { return error_of(-layout_.max_speed * settings_.duration); }

// The rules of Insect3dBody that live in code (the switch rule, the settling, the start on the
// floor): a run made under other rules must not resume under these.
constexpr std::uint32_t kBody3dRulesRevision = 1;

std::string Walker3dModel::fingerprint() const {
  Fingerprint f;
  add_model(f, model_.get());
  f.add(&kBody3dRulesRevision, sizeof kBody3dRulesRevision);
  return f.hex();
}

std::unique_ptr<Episode> Walker3dModel::start_episode() const { return std::make_unique<Walker3dEpisode>(*this); }

WalkStart Walker3dModel::draw_start(Rng& rng) const {
  std::vector<Interval> ranges;
  for (const auto& leg : layout_.legs) ranges.push_back({leg.angle_min, leg.angle_max});
  return draw_walk_start(rng, settings_, ranges, neurons());
}

Walker3dEpisode::Walker3dEpisode(const Walker3dModel& model)
    : model_(model),
      leg_params_(kLegControllerParams, 0.0),
      body_(model.body_model(), model.layout(), model.settings().control_step, model.settings().min_double_stance),
      driver_(body_, net_, model.layout().foot_down_threshold, model.settings().angle_input_scale) {
  net_.resize(model.neurons());
}

void Walker3dEpisode::configure(std::span<const double> params) {
  if (params.size() != model_.parameters().size())
    throw Error("walker3d task: got " + std::to_string(params.size()) + " parameters, the architecture needs " +
                std::to_string(model_.parameters().size()));
  std::copy_n(params.begin(), kLegControllerParams, leg_params_.begin());
  build_locomotion_network(net_, body_.leg_count(), model_.layout().neighbours, leg_params_,
                           params.subspan(kLegControllerParams, kCouplingParams));
  driver_.set_sensor_weights(sensor_weights(leg_params_));
}

double Walker3dEpisode::evaluate(std::span<const double> params, Rng& rng) {
  configure(params);
  records_.clear();
  const Walker3dSettings& settings = model_.settings();
  return mean_walk_error(
      settings, [&]() -> const WalkStart& { return start_ = model_.draw_start(rng); },
      [&](const WalkStart& start, bool sensors) {
        records_.push_back(run(start, sensors, settings.duration));
        return model_.error_of(records_.back().distance);
      });
}

void Walker3dEpisode::play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) {
  configure(params);
  const Walker3dSettings& settings = model_.settings();
  const PlayedTrial played = played_trial(settings.sensors, trial);
  for (int k = 0; k <= played.start_index; ++k) start_ = model_.draw_start(rng);
  records_.assign(1, run(start_, played.sensors, settings.duration,
                         [&] { observer.on_step(body_.model(), body_.data(), body_.time()); }));
}

TaskKind walker3d_task_kind() {
  return TaskKind{"walker3d",
                  "Six-legged walking on a physical 3-D insect (mjcf/insect3d.xml): the walker's controller, 50 "
                  "parameters; falls by physics",
                  declare_keys, [](const Config&) { return walker3d_parameters(); },
                  [](const Config& config) -> TaskModelPtr { return std::make_shared<Walker3dModel>(config); }};
}

std::shared_ptr<const Walker3dModel> load_walker3d_model(const Config& config) {
  if (config.task_name() != "walker3d")
    throw Error(config.source() + ": task.name: '" + config.task_name() + "' is not the walker3d task");
  return std::make_shared<Walker3dModel>(config);
}

}  // namespace evodyn

#include "evodyn/tasks/walker_task.hpp"

#include <optional>

#include "evodyn/genome_file.hpp"

namespace evodyn {
namespace {

SensorCondition parse_sensors(const std::string& text) {
  if (text == "off") return SensorCondition::Off;
  if (text == "mixed") return SensorCondition::Mixed;
  return SensorCondition::On;
}

void declare_keys(Schema& s, const char* model, bool coupled) {
  using T = ValueType;
  constexpr double inf = std::numeric_limits<double>::infinity();
  s.add({"task.model", T::String, std::string(model), "MJCF body (naming convention at the top of mjcf/insect.xml)"});
  s.add({"task.sensors", T::String, std::string("on"),
         "Leg-angle sensor: on (reflexive), off (central pattern generator: input forced to zero), "
         "mixed (error averaged with and without)", -inf, inf, {"on", "off", "mixed"}});
  s.add({"task.trials", T::Int, std::int64_t{1}, "Random starts (leg angles, neuron states) per evaluation", 1, 1000});
  s.add({"task.duration", T::Double, 220.0, "Time units per trial (the fitness's fixed time)", 0.1, 1e6});
  s.add({"task.timestep", T::Double, 0.0, "Time units per step, for body and network (0: the model's option timestep)", 0, 1});
  s.add({"task.start_angle_fraction", T::Double, 1.0, "Start leg angles uniform in this fraction of the hip range", 0, 1});
  s.add({"task.neuron_state_range", T::DoubleList, std::vector<double>{-1.0, 1.0}, "Initial neuron states uniform in [lo, hi]"});
  if (coupled)
    s.add({"task.leg_controller", T::String, std::string(),
           "Modular evolution: a 'leg' genome file (best.json) copied to every leg; only the 10 couplings evolve"});
}

std::vector<double> read_leg_controller(const std::string& path) {
  std::optional<GenomeRecord> read;
  try {
    read.emplace(read_genome_file(path));
  } catch (const Error& e) {
    throw Error(std::string("task.leg_controller: ") + e.what());
  }
  const GenomeRecord& leg = *read;
  if (leg.config.task_name() != "leg" || leg.parameters.size() != kLegControllerParams)
    throw Error("task.leg_controller: " + path + ": must be a genome of the 'leg' task (" +
                std::to_string(kLegControllerParams) + " parameters)");
  return leg.parameters;
}

}  // namespace

WalkerSettings WalkerSettings::from_config(const Config& config) {
  WalkerSettings s;
  s.model = config.get_string("task.model");
  s.sensors = parse_sensors(config.get_string("task.sensors"));
  s.trials = static_cast<int>(config.get_int("task.trials"));
  s.duration = config.get_double("task.duration");
  s.timestep = config.get_double("task.timestep");
  s.start_angle_fraction = config.get_double("task.start_angle_fraction");
  const auto& range = config.get_list("task.neuron_state_range");
  if (range.size() != 2 || !(range[0] <= range[1]))
    throw Error(config.source() + ": task.neuron_state_range: must be [lo, hi] with lo <= hi");
  s.state_range = {range[0], range[1]};
  if (config.schema().find("task.leg_controller")) s.leg_controller = config.get_string("task.leg_controller");
  return s;
}

WalkerTask::WalkerTask(const Config& config, bool coupled)
    : settings_(WalkerSettings::from_config(config)),
      coupled_(coupled),
      model_(load_model(settings_.model)),
      body_(model_.get(), settings_.model, settings_.timestep),
      driver_(body_, net_, custom_numeric(model_.get(), "foot_down_threshold", 0.5)) {
  max_speed_ = custom_numeric(model_.get(), "max_speed", 6.0);
  if (!settings_.leg_controller.empty()) fixed_leg_params_ = read_leg_controller(settings_.leg_controller);
  if (fixed_leg_params_.empty()) specs_ = leg_controller_parameters();
  if (coupled_) {
    const auto coupling = coupling_parameters();
    specs_.insert(specs_.end(), coupling.begin(), coupling.end());
  }
  leg_params_.assign(kLegControllerParams, 0.0);
  start_.angles.resize(body_.leg_count());
  start_.states.resize(static_cast<std::size_t>(kLegNeurons) * body_.leg_count());
  net_.resize(kLegNeurons * body_.leg_count());
}

void WalkerTask::configure(std::span<const double> params) {
  if (params.size() != specs_.size())
    throw Error("walker task: got " + std::to_string(params.size()) + " parameters, the architecture needs " +
                std::to_string(specs_.size()));
  std::span<const double> coupling;
  if (fixed_leg_params_.empty()) {
    std::copy_n(params.begin(), kLegControllerParams, leg_params_.begin());
    if (coupled_) coupling = params.subspan(kLegControllerParams);
  } else {
    leg_params_ = fixed_leg_params_;
    coupling = params;
  }
  build_locomotion_network(net_, body_.layout(), leg_params_, coupling);
  driver_.set_sensor_weights(sensor_weights(leg_params_));
}

WalkStart WalkerTask::draw_start(Rng& rng) const {
  WalkStart start;
  const double f = settings_.start_angle_fraction;
  for (const auto& leg : body_.layout().legs) start.angles.push_back(rng.uniform(f * leg.angle_min, f * leg.angle_max));
  for (int i = 0; i < net_.size(); ++i) start.states.push_back(rng.uniform(settings_.state_range.lo, settings_.state_range.hi));
  return start;
}

double WalkerTask::error_of(double distance, double duration) const {
  const double shortfall = max_speed_ * duration - distance;
  return shortfall * shortfall;
}

double WalkerTask::worst_fitness() const { return error_of(-max_speed_ * settings_.duration, settings_.duration); }

std::string WalkerTask::fingerprint() const {
  Fingerprint f;
  add_model(f, model_.get());
  return f.add(fixed_leg_params_).hex();
}

double WalkerTask::evaluate(std::span<const double> params, Rng& rng) {
  configure(params);
  double total = 0.0;
  int runs = 0;
  for (int trial = 0; trial < settings_.trials; ++trial) {
    start_ = draw_start(rng);
    // Mixed: the same start is walked with and without the sensor.
    if (settings_.sensors != SensorCondition::Off) {
      total += error_of(run(start_, true, settings_.duration), settings_.duration);
      ++runs;
    }
    if (settings_.sensors != SensorCondition::On) {
      total += error_of(run(start_, false, settings_.duration), settings_.duration);
      ++runs;
    }
  }
  return total / runs;
}

void WalkerTask::play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) {
  configure(params);
  const bool mixed = settings_.sensors == SensorCondition::Mixed;
  const int start_index = mixed ? trial / 2 : trial;
  for (int k = 0; k <= start_index; ++k) start_ = draw_start(rng);
  const bool sensors = mixed ? trial % 2 == 0 : settings_.sensors == SensorCondition::On;
  run(start_, sensors, settings_.duration, [&] { observer.on_step(body_.model(), body_.data(), body_.time()); });
}

namespace {

TaskRegistrar leg_registrar{TaskKind{
    "leg", "One-legged insect stepping (section 5.2): 5-neuron leg controller, 40 parameters",
    [](Schema& s) { declare_keys(s, "leg.xml", false); },
    [](const Config& config) -> std::unique_ptr<Task> { return std::make_unique<WalkerTask>(config, false); }}};

TaskRegistrar walker_registrar{TaskKind{
    "walker", "Six-legged walking (section 5.3): coupled leg controllers, 50 parameters (10 when modular)",
    [](Schema& s) { declare_keys(s, "insect.xml", true); },
    [](const Config& config) -> std::unique_ptr<Task> { return std::make_unique<WalkerTask>(config, true); }}};

}  // namespace
}  // namespace evodyn

#include "evodyn/tasks/walker/task.hpp"

#include <nlohmann/json.hpp>

#include "evodyn/base/read_file.hpp"
#include "evodyn/body/insect_features.hpp"
#include "evodyn/config/json_text.hpp"

namespace evodyn {
namespace {

void declare_keys(Schema& s, const char* model, bool coupled) {
  using T = ValueType;
  constexpr double inf = std::numeric_limits<double>::infinity();
  s.add({"task.model", T::String, std::string(model), "MJCF body (naming convention at the top of mjcf/insect.xml)"});
  declare_walk_keys(s);
  s.add({"task.timestep", T::Double, 0.0, "Time units per step, for body and network (0: the model's option timestep)", 0, 1});
  s.add({"task.fallen_stance", T::String, std::string("hold"),
         "What a fallen (unsupported) body's planted legs do: hold (keep their angles until it stands again) or "
         "slide (still down, each turns under its own command as a swinging leg, its foot sliding with it)",
         -inf, inf, {"hold", "slide"}});
  if (coupled)
    s.add({"task.leg_controller", T::String, std::string(),
           "Modular evolution: a 'leg' genome file (best.json) copied to every leg; only the 10 couplings evolve"});
  BodyGenes::declare_keys(s, insect_feature_table());
}

// The evolved parameters of a "leg" genome file, checked against the leg architecture.
std::vector<double> read_leg_controller(const std::string& path) {
  const std::string key = "task.leg_controller: ";
  const std::string not_a_leg = key + path + ": must be a genome of the 'leg' task (" +
                                std::to_string(leg_controller_parameters().size()) + " parameters)";
  std::string text;
  try {
    text = read_file(path);
  } catch (const Error& e) {
    throw Error(key + e.what());
  }
  const nlohmann::json genome = parse_json_text(text, key + path + ": ");
  try {
    const auto parameters = genome.at("parameters").get<std::vector<double>>();
    if (genome.at("config").at("task.name").get<std::string>() != "leg" ||
        parameters.size() != leg_controller_parameters().size())
      throw Error(not_a_leg);
    return parameters;
  } catch (const nlohmann::json::exception&) {
    throw Error(not_a_leg);
  }
}

std::vector<ParamSpec> locomotion_parameters(const Config& config, bool coupled) {
  std::vector<ParamSpec> specs;
  const bool modular = config.schema().find("task.leg_controller") && !config.get_string("task.leg_controller").empty();
  if (!modular) specs = leg_controller_parameters();
  if (coupled) {
    const auto coupling = coupling_parameters();
    specs.insert(specs.end(), coupling.begin(), coupling.end());
  }
  const auto genes = BodyGenes::from_config(config, insect_feature_table()).parameters();
  specs.insert(specs.end(), genes.begin(), genes.end());
  return specs;
}

}  // namespace

WalkerSettings WalkerSettings::from_config(const Config& config) {
  WalkerSettings s;
  static_cast<WalkSettings&>(s) = WalkSettings::from_config(config);
  s.model = config.get_string("task.model");
  s.timestep = config.get_double("task.timestep");
  s.fallen_stance = parse_fallen_stance(config.get_string("task.fallen_stance"));
  if (config.schema().find("task.leg_controller")) s.leg_controller = config.get_string("task.leg_controller");
  return s;
}

WalkerModel::WalkerModel(const Config& config, bool coupled)
    : settings_(WalkerSettings::from_config(config)),
      coupled_(coupled),
      specs_(locomotion_parameters(config, coupled)),
      model_(shared_model(settings_.model)),
      layout_(InsectLayout::from_model(model_.get(), settings_.model)),
      max_speed_(layout_.max_speed),
      foot_down_threshold_(custom_numeric(model_.get(), "foot_down_threshold", 0.5)) {
  if (!settings_.leg_controller.empty()) fixed_leg_params_ = read_leg_controller(settings_.leg_controller);
  if (BodyGenes genes = BodyGenes::from_config(config, insect_feature_table()); !genes.empty())
    bodies_ = std::make_shared<const GenomeBodies>(std::move(genes), settings_.model, layout_, config.source());
}

std::span<const double> WalkerModel::body_gene_values(std::span<const double> params) const {
  return params.subspan(controller_parameter_count());
}

std::string WalkerModel::progress_note() const {
  return bodies_ ? note_.next(bodies_->counts()) : std::string();
}

std::unique_ptr<Episode> WalkerModel::start_episode() const { return std::make_unique<WalkerEpisode>(*this); }

WalkStart WalkerModel::draw_start(Rng& rng, const InsectLayout& layout) const {
  std::vector<Interval> ranges;
  for (const auto& leg : layout.legs) ranges.push_back({leg.angle_min, leg.angle_max});
  return draw_walk_start(rng, settings_, ranges, neurons());
}

double WalkerModel::error_of(double distance, double duration) const {
  return walk_error(max_speed_, distance, duration);
}

double WalkerModel::worst_error() const { return error_of(-max_speed_ * settings_.duration, settings_.duration); }

// The body's rules that live in code rather than in the MJCF (InsectBody): a run made under
// other rules must not resume under these. 2: a step that leaves the support polygon falls
// where it crosses the edge (1 checked support only at a step's start).
constexpr std::uint32_t kBodyRulesRevision = 2;

std::string WalkerModel::fingerprint() const {
  Fingerprint f;
  add_model(f, model_.get());
  f.add(&kBodyRulesRevision, sizeof kBodyRulesRevision);
  // Sliding feet are another body rule; holding ones, the rule of every earlier run, leave the
  // fingerprint as it was.
  if (settings_.fallen_stance == FallenStance::Slide) {
    constexpr char kSlide[] = "fallen_stance=slide";
    f.add(kSlide, sizeof kSlide - 1);
  }
  f.add(fixed_leg_params_);
  // The template is the body above; what the genes vary of it is the declaration.
  if (bodies_) bodies_->genes().add_to(f);
  return f.hex();
}

WalkerEpisode::WalkerEpisode(const WalkerModel& model)
    : model_(model),
      leg_params_(kLegControllerParams, 0.0),
      body_(model.body_model(), model.layout(), model.settings().timestep, model.settings().fallen_stance),
      driver_(body_, net_, model.foot_down_threshold(), model.settings().angle_input_scale) {
  start_.angles.resize(body_.leg_count());
  start_.states.resize(static_cast<std::size_t>(model.neurons()));
  net_.resize(model.neurons());
}

void WalkerEpisode::configure(std::span<const double> params) {
  if (params.size() != model_.parameters().size())
    throw Error("walker task: got " + std::to_string(params.size()) + " parameters, the architecture needs " +
                std::to_string(model_.parameters().size()));
  if (const GenomeBodies* bodies = model_.genome_bodies()) use_body(bodies->body(model_.body_gene_values(params)));
  std::span<const double> coupling;
  if (model_.fixed_leg_params().empty()) {
    std::copy_n(params.begin(), kLegControllerParams, leg_params_.begin());
    if (model_.coupled()) coupling = params.subspan(kLegControllerParams, kCouplingParams);
  } else {
    leg_params_ = model_.fixed_leg_params();
    coupling = params.first(model_.controller_parameter_count());
  }
  build_locomotion_network(net_, body_.layout(), leg_params_, coupling);
  driver_.set_sensor_weights(sensor_weights(leg_params_));
}

void WalkerEpisode::use_body(std::shared_ptr<const GenomeBody> body) {
  if (body == genome_body_) return;
  // The driver holds body_ by reference: the new body is assigned into the same object.
  body_ = InsectBody(body->model.get(), body->layout, model_.settings().timestep, model_.settings().fallen_stance);
  genome_body_ = std::move(body);
}

double WalkerEpisode::evaluate(std::span<const double> params, Rng& rng) {
  configure(params);
  const WalkerSettings& settings = model_.settings();
  return mean_walk_error(
      settings, [&]() -> const WalkStart& { return start_ = model_.draw_start(rng, body_.layout()); },
      [&](const WalkStart& start, bool sensors) {
        return model_.error_of(run(start, sensors, settings.duration), settings.duration);
      });
}

void WalkerEpisode::play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) {
  configure(params);
  const WalkerSettings& settings = model_.settings();
  const PlayedTrial played = played_trial(settings.sensors, trial);
  for (int k = 0; k <= played.start_index; ++k) start_ = model_.draw_start(rng, body_.layout());
  run(start_, played.sensors, settings.duration, [&] {
    body_.refresh_kinematics();
    observer.on_step(body_.model(), body_.data(), body_.time());
  });
}

TaskKind leg_task_kind() {
  return TaskKind{"leg", "One-legged insect stepping (section 5.2): 5-neuron leg controller, 40 parameters",
                  [](Schema& s) { declare_keys(s, "leg.xml", false); },
                  [](const Config& config) { return locomotion_parameters(config, false); },
                  [](const Config& config) -> TaskModelPtr { return std::make_shared<WalkerModel>(config, false); }};
}

TaskKind walker_task_kind() {
  return TaskKind{"walker", "Six-legged walking (section 5.3): coupled leg controllers, 50 parameters (10 when modular)",
                  [](Schema& s) { declare_keys(s, "insect.xml", true); },
                  [](const Config& config) { return locomotion_parameters(config, true); },
                  [](const Config& config) -> TaskModelPtr { return std::make_shared<WalkerModel>(config, true); }};
}

std::shared_ptr<const WalkerModel> load_walker_model(const Config& config) {
  const std::string& name = config.task_name();
  if (name != "leg" && name != "walker")
    throw Error(config.source() + ": task.name: '" + name + "' is not a locomotion task (leg or walker)");
  return std::make_shared<WalkerModel>(config, name == "walker");
}

}  // namespace evodyn

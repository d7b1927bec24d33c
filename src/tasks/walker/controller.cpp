#include "evodyn/tasks/walker/controller.hpp"

namespace evodyn {
namespace {

// Offsets into a leg controller's 40 parameters.
constexpr std::size_t kTau = 0, kTheta = 5, kWeights = 10, kSensor = 35;

}  // namespace

const char* leg_neuron_name(int neuron) {
  static const char* names[kLegNeurons] = {"foot", "backward", "forward", "inter_a", "inter_b"};
  return names[neuron];
}

std::vector<ParamSpec> leg_controller_parameters() {
  std::vector<ParamSpec> specs;
  for (int i = 0; i < kLegNeurons; ++i)
    specs.push_back({std::string("tau[") + leg_neuron_name(i) + "]", ParamKind::TimeConstant});
  for (int i = 0; i < kLegNeurons; ++i)
    specs.push_back({std::string("theta[") + leg_neuron_name(i) + "]", ParamKind::Threshold});
  for (int from = 0; from < kLegNeurons; ++from)
    for (int to = 0; to < kLegNeurons; ++to)
      specs.push_back({std::string("w[") + leg_neuron_name(from) + "->" + leg_neuron_name(to) + "]", ParamKind::Weight});
  for (int i = 0; i < kLegNeurons; ++i)
    specs.push_back({std::string("ws[") + leg_neuron_name(i) + "]", ParamKind::InputWeight});
  return specs;
}

std::vector<ParamSpec> coupling_parameters() {
  std::vector<ParamSpec> specs;
  for (const char* kind : {"crossbody", "intersegmental"})
    for (int i = 0; i < kLegNeurons; ++i)
      specs.push_back({std::string("w_") + kind + "[" + leg_neuron_name(i) + "]", ParamKind::Weight});
  return specs;
}

std::span<const double> sensor_weights(std::span<const double> leg_params) {
  return leg_params.subspan(kSensor, kLegNeurons);
}

void build_locomotion_network(Ctrnn& net, const InsectLayout& layout, std::span<const double> leg_params,
                              std::span<const double> coupling) {
  build_locomotion_network(net, static_cast<int>(layout.legs.size()), {layout.crossbody, layout.intersegmental},
                           leg_params, coupling);
}

void build_locomotion_network(Ctrnn& net, int legs, const LegNeighbours& neighbours,
                              std::span<const double> leg_params, std::span<const double> coupling) {
  net.resize(kLegNeurons * legs);
  for (int from = 0; from < net.size(); ++from)
    for (int to = 0; to < net.size(); ++to) net.set_weight(from, to, 0.0);
  for (int leg = 0; leg < legs; ++leg) {
    const int base = kLegNeurons * leg;
    for (int i = 0; i < kLegNeurons; ++i) {
      net.set_time_constant(base + i, leg_params[kTau + i]);
      net.set_threshold(base + i, leg_params[kTheta + i]);
      for (int j = 0; j < kLegNeurons; ++j) net.set_weight(base + i, base + j, leg_params[kWeights + kLegNeurons * i + j]);
    }
  }
  if (coupling.empty()) return;
  auto couple = [&](const std::vector<std::pair<int, int>>& pairs, std::size_t offset) {
    for (const auto& [a, b] : pairs)
      for (int i = 0; i < kLegNeurons; ++i) {
        const double w = coupling[offset + i];
        net.set_weight(kLegNeurons * a + i, kLegNeurons * b + i, w);
        net.set_weight(kLegNeurons * b + i, kLegNeurons * a + i, w);
      }
  };
  couple(neighbours.crossbody, 0);
  couple(neighbours.intersegmental, kLegNeurons);
}

}  // namespace evodyn

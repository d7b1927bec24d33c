#include "evodyn/tasks/chemotaxis/network.hpp"

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

// Bilateral: neuron i has class i / 2 (sensor, motor, inter) and side i % 2 (left, right).
constexpr const char* kBilateralClasses[] = {"sensor", "motor", "inter"};
constexpr int kBilateralWeightBase = 6;  // after 3 time constants and 3 thresholds

int bilateral_weight_index(int from, int to) {
  const bool ipsilateral = (from % 2) == (to % 2);
  return kBilateralWeightBase + (to / 2) * 6 + (from / 2) * 2 + (ipsilateral ? 0 : 1);
}

ChemotaxisLayout make_bilateral_layout() {
  ChemotaxisLayout layout;
  layout.neurons = 6;
  layout.sensor_neurons = {0, 1};
  layout.sensor_sites = {"sensor_left", "sensor_right"};
  layout.motor_left = 2;
  layout.motor_right = 3;
  layout.neuron_names = {"sensor_L", "sensor_R", "motor_L", "motor_R", "inter_L", "inter_R"};
  return layout;
}

ChemotaxisLayout make_single_sensor_layout(int neurons) {
  ChemotaxisLayout layout;
  layout.neurons = neurons;
  layout.sensor_neurons = {0};
  layout.sensor_sites = {"sensor_front"};
  layout.motor_left = 1;
  layout.motor_right = 2;
  layout.neuron_names = {"sensor", "motor_L", "motor_R"};
  for (int i = 3; i < neurons; ++i) layout.neuron_names.push_back("inter_" + std::to_string(i - 2));
  return layout;
}

}  // namespace

ChemotaxisArchitecture parse_chemotaxis_architecture(const std::string& name) {
  if (name == "bilateral6") return ChemotaxisArchitecture::Bilateral6;
  if (name == "single5") return ChemotaxisArchitecture::SingleSensor5;
  if (name == "single6") return ChemotaxisArchitecture::SingleSensor6;
  throw Error("task.architecture: '" + name + "' is not one of: bilateral6, single5, single6");
}

const ChemotaxisLayout& chemotaxis_layout(ChemotaxisArchitecture architecture) {
  static const ChemotaxisLayout bilateral = make_bilateral_layout();
  static const ChemotaxisLayout single5 = make_single_sensor_layout(5);
  static const ChemotaxisLayout single6 = make_single_sensor_layout(6);
  switch (architecture) {
    case ChemotaxisArchitecture::Bilateral6: return bilateral;
    case ChemotaxisArchitecture::SingleSensor5: return single5;
    case ChemotaxisArchitecture::SingleSensor6: return single6;
  }
  return bilateral;
}

std::vector<ParamSpec> chemotaxis_parameters(ChemotaxisArchitecture architecture) {
  std::vector<ParamSpec> specs;
  if (architecture == ChemotaxisArchitecture::Bilateral6) {
    for (const char* c : kBilateralClasses) specs.push_back({std::string("tau[") + c + "]", ParamKind::TimeConstant});
    for (const char* c : kBilateralClasses) specs.push_back({std::string("theta[") + c + "]", ParamKind::Threshold});
    for (const char* to : kBilateralClasses)
      for (const char* from : kBilateralClasses)
        for (const char* side : {"ipsi", "contra"})
          specs.push_back({std::string("w[") + from + " " + side + "->" + to + "]", ParamKind::Weight});
    return specs;
  }
  const auto& names = chemotaxis_layout(architecture).neuron_names;
  for (const auto& n : names) specs.push_back({"tau[" + n + "]", ParamKind::TimeConstant});
  for (const auto& n : names) specs.push_back({"theta[" + n + "]", ParamKind::Threshold});
  for (const auto& to : names)
    for (const auto& from : names) specs.push_back({"w[" + from + "->" + to + "]", ParamKind::Weight});
  return specs;
}

void build_chemotaxis_network(ChemotaxisArchitecture architecture, std::span<const double> params,
                              Ctrnn& network) {
  const int n = chemotaxis_layout(architecture).neurons;
  const std::size_t expected = architecture == ChemotaxisArchitecture::Bilateral6
                                   ? 24
                                   : static_cast<std::size_t>(2 * n + n * n);
  if (params.size() != expected)
    throw Error("chemotaxis: " + std::to_string(params.size()) + " parameters given, the architecture needs " +
                std::to_string(expected));
  if (network.size() != n) network.resize(n);
  if (architecture == ChemotaxisArchitecture::Bilateral6) {
    for (int i = 0; i < n; ++i) {
      network.set_time_constant(i, params[i / 2]);
      network.set_threshold(i, params[3 + i / 2]);
      for (int from = 0; from < n; ++from) network.set_weight(from, i, params[bilateral_weight_index(from, i)]);
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    network.set_time_constant(i, params[i]);
    network.set_threshold(i, params[n + i]);
    for (int from = 0; from < n; ++from) network.set_weight(from, i, params[2 * n + i * n + from]);
  }
}

}  // namespace evodyn

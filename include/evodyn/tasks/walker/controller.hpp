#pragma once
// The locomotion controllers of section 5 (Fig. 10): a five-neuron fully
// interconnected leg controller whose every neuron takes a weighted leg-angle input,
// copied to every leg and coupled neuron-to-same-neuron between adjacent legs with
// symmetric crossbody and intersegmental weights.
#include <span>
#include <string>
#include <vector>

#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/genome/encoding.hpp"
#include "evodyn/tasks/walker/body.hpp"
#include "evodyn/tasks/walker/leg_labels.hpp"

namespace evodyn {

// Neuron order within a leg controller.
enum LegNeuron : int { kFootNeuron = 0, kBackwardNeuron = 1, kForwardNeuron = 2, kInterNeuronA = 3, kInterNeuronB = 4 };
inline constexpr int kLegNeurons = 5;
const char* leg_neuron_name(int neuron);

// 5 time constants, 5 thresholds, 25 weights (from-major), 5 sensor weights = 40.
std::vector<ParamSpec> leg_controller_parameters();
// 5 crossbody then 5 intersegmental weights = 10.
std::vector<ParamSpec> coupling_parameters();
inline constexpr std::size_t kLegControllerParams = 40;
inline constexpr std::size_t kCouplingParams = 10;

// Sets `net` to one leg controller per leg of `layout` (neuron kLegNeurons * leg + i),
// coupled as the paper's Fig. 10B when `coupling` holds 10 weights (empty: uncoupled).
void build_locomotion_network(Ctrnn& net, const InsectLayout& layout, std::span<const double> leg_params,
                              std::span<const double> coupling);
// The same for any body with `legs` legs and these neighbours (leg_labels.hpp).
void build_locomotion_network(Ctrnn& net, int legs, const LegNeighbours& neighbours,
                              std::span<const double> leg_params, std::span<const double> coupling);
// The five sensor weights w_s of a leg controller's parameters.
std::span<const double> sensor_weights(std::span<const double> leg_params);

// Runs a locomotion network on a body: sensing, foot states and hip commands each step. A Body
// is the planar InsectBody or the 3-D Insect3dBody: it has leg_count(), leg_angle(leg),
// set_foot(leg, down), set_command(leg, command), dt() (one control step) and step().
template <class Body>
class LocomotionDriver {
 public:
  // angle_scale: the sensor's reading per radian of hip angle, which the weights w_s multiply.
  LocomotionDriver(Body& body, Ctrnn& net, double foot_down_threshold, double angle_scale)
      : body_(body), net_(net), threshold_(foot_down_threshold), angle_scale_(angle_scale) {}
  void set_sensor_weights(std::span<const double> weights) { weights_ = weights; }
  void set_sensors(bool on) { sensors_ = on; }
  // Feet follow the current outputs (used at the start of a trial).
  void apply_outputs() {
    for (int leg = 0; leg < body_.leg_count(); ++leg) {
      const int base = kLegNeurons * leg;
      body_.set_foot(leg, net_.output(base + kFootNeuron) > threshold_);
      body_.set_command(leg, net_.output(base + kForwardNeuron) - net_.output(base + kBackwardNeuron));
    }
  }
  // Sense, step the network, act, step the body.
  void step() {
    for (int leg = 0; leg < body_.leg_count(); ++leg) {
      const double angle = sensors_ ? angle_scale_ * body_.leg_angle(leg) : 0.0;
      for (int i = 0; i < kLegNeurons; ++i) net_.set_input(kLegNeurons * leg + i, weights_[i] * angle);
    }
    net_.step(body_.dt());
    apply_outputs();
    body_.step();
  }

 private:
  Body& body_;
  Ctrnn& net_;
  double threshold_;
  double angle_scale_;
  std::span<const double> weights_;
  bool sensors_ = true;
};

}  // namespace evodyn

#pragma once
// Controller architectures of the chemotaxis agent (section 3): which neurons exist, which
// read a chemical sensor, which drive the two motors, and how a parameter vector fills a
// CTRNN.
//
// bilateral6 (the paper's): 6 fully interconnected neurons, a left/right pair each of
//   sensory, motor and interneurons, with bilateral symmetry: mirrored neurons share time
//   constant and threshold, and w(a->b) = w(mirror a -> mirror b). That leaves 3 time
//   constants, 3 thresholds and 18 weights: 24 parameters. Neurons 0/1 sensor L/R,
//   2/3 motor L/R, 4/5 inter L/R.
// single5 / single6 (the single-sensor variant): one sensor on the midline, so no mirror
//   symmetry can hold; 1 sensory neuron, motor L and R, and 2 or 3 interneurons, fully
//   interconnected with every parameter free: 35 and 48 parameters. Neuron 0 sensor,
//   1/2 motor L/R, then the interneurons.
#include <span>
#include <string>
#include <vector>

#include "evodyn/ctrnn/ctrnn.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn {

enum class ChemotaxisArchitecture { Bilateral6, SingleSensor5, SingleSensor6 };
ChemotaxisArchitecture parse_chemotaxis_architecture(const std::string& name);

struct ChemotaxisLayout {
  int neurons = 0;
  std::vector<int> sensor_neurons;  // in the order of sensor_sites
  std::vector<std::string> sensor_sites;  // MJCF site names
  int motor_left = 0, motor_right = 0;
  std::vector<std::string> neuron_names;
};

const ChemotaxisLayout& chemotaxis_layout(ChemotaxisArchitecture architecture);
std::vector<ParamSpec> chemotaxis_parameters(ChemotaxisArchitecture architecture);

// Writes time constants, thresholds and weights into `network` (resized only if its size
// differs, so reuse allocates nothing).
void build_chemotaxis_network(ChemotaxisArchitecture architecture, std::span<const double> params,
                              Ctrnn& network);

}  // namespace evodyn

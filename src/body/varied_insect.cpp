#include "evodyn/base/read_file.hpp"
#include "evodyn/body/insect_generator.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/walker/body.hpp"

namespace evodyn {

VariedInsect make_varied_insect(const std::string& from, const InsectVariation& variation, const std::string& out) {
  const std::string source = resolve_model_path(from).string();
  VariedInsect body{generate_insect(read_file(source), from, variation), {}};
  // A body MuJoCo cannot load or the walker cannot read legs from is refused, not handed on.
  const ModelPtr model = load_model_from_string(body.xml, out);
  body.legs = InsectLayout::from_model(model.get(), out).labels();
  return body;
}

}  // namespace evodyn

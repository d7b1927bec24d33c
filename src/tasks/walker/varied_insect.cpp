#include "evodyn/tasks/walker/varied_insect.hpp"

#include "evodyn/base/read_file.hpp"
#include "evodyn/tasks/walker3d/body.hpp"

namespace evodyn {
namespace {

// The 3-D insect's torso is on a free joint named torso (mjcf/insect3d.xml); the planar
// insect's slides on torso_x.
bool has_free_torso(const mjModel* model) {
  const int joint = mj_name2id(model, mjOBJ_JOINT, "torso");
  return joint >= 0 && model->jnt_type[joint] == mjJNT_FREE;
}

}  // namespace

CompiledInsect compile_insect(const std::string& xml, const std::string& name, const std::filesystem::path& as_file) {
  ModelPtr model = load_model_from_string(xml, name, as_file);
  InsectLayout layout = InsectLayout::from_model(model.get(), name);
  return {std::move(model), std::move(layout)};
}

VariedInsect make_varied_insect(const std::string& from, const InsectVariation& variation, const std::string& out) {
  const std::filesystem::path source = resolve_model_path(from);
  VariedInsect body{generate_insect(read_file(source), from, variation), {}};
  // A body MuJoCo cannot load or its task (walker, or walker3d for the 3-D insect) cannot read
  // legs from is refused, not handed on.
  const ModelPtr model = load_model_from_string(body.xml, out, std::filesystem::absolute(source));
  body.legs = has_free_torso(model.get()) ? Insect3dLayout::from_model(model.get(), out).labels()
                                          : InsectLayout::from_model(model.get(), out).labels();
  return body;
}

}  // namespace evodyn

// Reading the 3-D insect from the names of its parts (the convention at the top of
// mjcf/insect3d.xml), so an edited body runs without a code change.

#include "evodyn/sim/part_names.hpp"
#include "evodyn/tasks/walker3d/body.hpp"

namespace evodyn {
namespace {

// The joint `name` of `body`, of `type`.
int require_joint(const mjModel* m, const PartNames& find, const std::string& name, mjtJoint type,
                  const char* type_name, int body, const std::string& body_name) {
  const int j = find.require(mjOBJ_JOINT, name, "joint");
  find.check(m->jnt_type[j] == type && m->jnt_bodyid[j] == body, name,
             std::string("must be a ") + type_name + " joint of body '" + body_name + "'");
  return j;
}

int require_actuator(const mjModel* m, const PartNames& find, const std::string& name, int joint,
                     const std::string& joint_name) {
  const int a = find.require(mjOBJ_ACTUATOR, name, "actuator");
  find.check(m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == joint, name,
             "must act on joint '" + joint_name + "'");
  return a;
}

Leg3dLayout read_leg(const mjModel* m, const PartNames& find, const LegLabel& name, int torso) {
  const std::string& label = name.label;
  Leg3dLayout leg;
  leg.name = name;
  const int leg_body = find.require(mjOBJ_BODY, "leg_" + label, "body");
  find.check(m->body_parentid[leg_body] == torso, "leg_" + label, "must be a child of body 'torso'");
  const int foot_body = find.require(mjOBJ_BODY, "foot_" + label, "body");
  find.check(m->body_parentid[foot_body] == leg_body, "foot_" + label, "must be a child of body 'leg_" + label + "'");

  const int hip = require_joint(m, find, "hip_" + label, mjJNT_HINGE, "hinge", leg_body, "leg_" + label);
  find.check(m->jnt_limited[hip] != 0, "hip_" + label, "must have a limited range");
  leg.hip_qpos = m->jnt_qposadr[hip];
  leg.angle_min = m->jnt_range[2 * hip];
  leg.angle_max = m->jnt_range[2 * hip + 1];
  leg.swing = require_actuator(m, find, "swing_" + label, hip, "hip_" + label);

  const int lift = require_joint(m, find, "lift_" + label, mjJNT_SLIDE, "slide", foot_body, "foot_" + label);
  const double* axis = m->jnt_axis + 3 * lift;
  find.check(axis[0] == 0 && axis[1] == 0 && axis[2] > 0, "lift_" + label, "must slide along +z (up)");
  leg.lift_qpos = m->jnt_qposadr[lift];
  leg.lift = require_actuator(m, find, "lift_" + label, lift, "lift_" + label);
  find.check(m->actuator_biastype[leg.lift] == mjBIAS_AFFINE, "lift_" + label, "must be a position servo");

  leg.foot_geom = find.require(mjOBJ_GEOM, "foot_" + label, "geom");
  find.check(m->geom_bodyid[leg.foot_geom] == foot_body && m->geom_type[leg.foot_geom] == mjGEOM_SPHERE,
             "foot_" + label, "must be a sphere geom of body 'foot_" + label + "'");
  if (mj_name2id(m, mjOBJ_JOINT, ("stretch_" + label).c_str()) >= 0)
    leg.stretch_qpos = m->jnt_qposadr[require_joint(m, find, "stretch_" + label, mjJNT_SLIDE, "slide", foot_body,
                                                    "foot_" + label)];
  return leg;
}

}  // namespace

Insect3dLayout Insect3dLayout::from_model(const mjModel* m, const std::string& source) {
  const PartNames find(m, source, "mjcf/insect3d.xml");
  Insect3dLayout layout;
  const int torso = find.require(mjOBJ_BODY, "torso", "body");
  layout.torso_body = torso;
  const int free = require_joint(m, find, "torso", mjJNT_FREE, "free", torso, "torso");
  layout.torso_qpos = m->jnt_qposadr[free];
  layout.belly_geom = find.require(mjOBJ_GEOM, "belly", "geom");
  find.check(m->geom_bodyid[layout.belly_geom] == torso, "belly", "must be a geom of body 'torso'");

  const std::vector<LegLabel> labels = find_leg_labels(m, source);
  for (const LegLabel& label : labels) layout.legs.push_back(read_leg(m, find, label, torso));
  layout.neighbours = leg_neighbours(labels);

  layout.max_speed = custom_numeric(m, "max_speed", layout.max_speed);
  find.check(layout.max_speed > 0, "max_speed", "must be positive (the fitness's ideal speed)");
  layout.foot_down_threshold = custom_numeric(m, "foot_down_threshold", layout.foot_down_threshold);
  layout.foot_down_target = find.numeric("foot_down_target");
  layout.foot_up_target = find.numeric("foot_up_target");
  find.check(layout.foot_up_target > layout.foot_down_target, "foot_up_target", "must lie above foot_down_target");
  return layout;
}

std::vector<std::string> Insect3dLayout::labels() const {
  std::vector<std::string> out;
  for (const auto& leg : legs) out.push_back(leg.name.label);
  return out;
}

}  // namespace evodyn

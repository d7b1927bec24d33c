// Reading an insect body from the names of its parts, so an edited MJCF (other leg
// counts, hips, masses, ranges) runs without a code change.
#include <cmath>

#include "evodyn/sim/part_names.hpp"
#include "evodyn/tasks/walker/body.hpp"
#include "evodyn/tasks/walker/leg_labels.hpp"

namespace evodyn {
namespace {


// The leg's rest direction and hip axis in the torso's frame, its length, and the thrust a unit
// command makes in stance: the hip's torque at full command over the lever of the leg.
void read_leg_geometry(const mjModel* m, const PartNames& find, LegLayout& leg) {
  find.check(m->jnt_pos[3 * leg.hip_joint] == 0 && m->jnt_pos[3 * leg.hip_joint + 1] == 0 &&
                 m->jnt_pos[3 * leg.hip_joint + 2] == 0,
             "hip_" + leg.label, "must sit at the origin of body 'leg_" + leg.label + "' (the hip)");
  const double* to_foot = m->body_pos + 3 * leg.foot_body;
  leg.length = mju_norm3(to_foot);
  find.check(leg.length > 0, "foot_" + leg.label, "sits at its hip: the leg has no length");
  const double* frame = m->body_quat + 4 * leg.leg_body;
  mju_rotVecQuat(leg.direction, to_foot, frame);
  mju_scl3(leg.direction, leg.direction, 1.0 / leg.length);
  mju_rotVecQuat(leg.axis, m->jnt_axis + 3 * leg.hip_joint, frame);
  find.check(std::abs(mju_dot3(leg.direction, leg.axis)) < 1e-9, "hip_" + leg.label,
             "its axis must be perpendicular to the leg (hip to foot_" + leg.label + ")");
  leg.thrust_gain = m->actuator_gear[6 * leg.actuator] / leg.length;
}

LegLayout read_leg(const mjModel* m, const PartNames& find, const std::string& label, char side, int segment,
                   int torso) {
  LegLayout leg;
  leg.label = label;
  leg.side = side;
  leg.segment = segment;
  const int leg_body = find.require(mjOBJ_BODY, "leg_" + label, "body");
  find.check(m->body_parentid[leg_body] == torso, "leg_" + label, "must be a child of body 'torso'");
  leg.leg_body = leg_body;
  leg.foot_body = find.require(mjOBJ_BODY, "foot_" + label, "body");
  find.check(m->body_parentid[leg.foot_body] == leg_body, "foot_" + label, "must be a child of body 'leg_" + label + "'");
  leg.foot_site = find.require(mjOBJ_SITE, "foot_" + label, "site");
  leg.foot_geom = find.require(mjOBJ_GEOM, "foot_" + label, "geom");

  leg.hip_joint = find.require(mjOBJ_JOINT, "hip_" + label, "joint");
  find.check(m->jnt_type[leg.hip_joint] == mjJNT_HINGE && m->jnt_bodyid[leg.hip_joint] == leg_body,
             "hip_" + label, "must be a hinge joint of body 'leg_" + label + "'");
  find.check(m->jnt_limited[leg.hip_joint] != 0, "hip_" + label, "must have a limited range");
  leg.hip_qpos = m->jnt_qposadr[leg.hip_joint];
  leg.hip_dof = m->jnt_dofadr[leg.hip_joint];
  leg.angle_min = m->jnt_range[2 * leg.hip_joint];
  leg.angle_max = m->jnt_range[2 * leg.hip_joint + 1];

  const int stretch = find.require(mjOBJ_JOINT, "stretch_" + label, "joint");
  find.check(m->jnt_type[stretch] == mjJNT_SLIDE && m->jnt_bodyid[stretch] == leg.foot_body,
             "stretch_" + label, "must be a slide joint of body 'foot_" + label + "'");
  leg.stretch_qpos = m->jnt_qposadr[stretch];
  leg.stretch_dof = m->jnt_dofadr[stretch];

  leg.actuator = find.require(mjOBJ_ACTUATOR, "swing_" + label, "actuator");
  find.check(m->actuator_trntype[leg.actuator] == mjTRN_JOINT && m->actuator_trnid[2 * leg.actuator] == leg.hip_joint,
             "swing_" + label, "must act on joint 'hip_" + label + "'");

  const int sensor = find.require(mjOBJ_SENSOR, "angle_" + label, "sensor");
  find.check(m->sensor_type[sensor] == mjSENS_JOINTPOS && m->sensor_objid[sensor] == leg.hip_joint,
             "angle_" + label, "must be a jointpos sensor of joint 'hip_" + label + "'");
  leg.angle_qpos = m->jnt_qposadr[m->sensor_objid[sensor]];
  read_leg_geometry(m, find, leg);

  leg.pin = find.require(mjOBJ_EQUALITY, "pin_" + label, "equality");
  find.check(m->eq_type[leg.pin] == mjEQ_CONNECT && m->eq_obj1id[leg.pin] == leg.foot_body && m->eq_obj2id[leg.pin] == 0,
             "pin_" + label, "must be a connect constraint between body 'foot_" + label + "' and the world");
  const double* anchor = m->eq_data + mjNEQDATA * leg.pin;
  find.check(anchor[0] == 0 && anchor[1] == 0 && anchor[2] == 0, "pin_" + label,
             "must hold the foot at its body's origin (anchor=\"0 0 0\")");
  return leg;
}

}  // namespace

InsectLayout InsectLayout::from_model(const mjModel* m, const std::string& source) {
  const PartNames find(m, source, "mjcf/insect.xml");
  InsectLayout layout;
  layout.torso_body = find.require(mjOBJ_BODY, "torso", "body");
  const int forward = find.require(mjOBJ_JOINT, "torso_x", "joint");
  find.check(m->jnt_type[forward] == mjJNT_SLIDE && m->jnt_bodyid[forward] == layout.torso_body, "torso_x",
             "must be a slide joint of body 'torso'");
  layout.forward_joint = forward;
  layout.forward_qpos = m->jnt_qposadr[forward];
  layout.forward_dof = m->jnt_dofadr[forward];
  for (const char* name : {"torso_x", "torso_y", "torso_yaw"}) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name);
    if (j < 0) continue;
    find.check(m->jnt_bodyid[j] == layout.torso_body && m->jnt_type[j] != mjJNT_FREE && m->jnt_type[j] != mjJNT_BALL,
               name, "must be a slide or hinge joint of body 'torso'");
    layout.torso_joint.push_back(j);
    if (m->jnt_type[j] != mjJNT_SLIDE) layout.torso_only_slides = false;
    layout.torso_qpos.push_back(m->jnt_qposadr[j]);
    layout.torso_dof.push_back(m->jnt_dofadr[j]);
  }

  const std::vector<LegLabel> labels = find_leg_labels(m, source);
  for (const LegLabel& leg : labels)
    layout.legs.push_back(read_leg(m, find, leg.label, leg.side, leg.segment, layout.torso_body));

  layout.max_speed = custom_numeric(m, "max_speed", layout.max_speed);
  find.check(layout.max_speed > 0, "max_speed", "must be positive (the body's speed limit)");
  LegNeighbours pairs = leg_neighbours(labels);
  layout.crossbody = std::move(pairs.crossbody);
  layout.intersegmental = std::move(pairs.intersegmental);
  return layout;
}

std::vector<std::string> InsectLayout::labels() const {
  std::vector<std::string> out;
  for (const auto& leg : legs) out.push_back(leg.label);
  return out;
}

}  // namespace evodyn

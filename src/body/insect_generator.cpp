#include "evodyn/body/insect_generator.hpp"

#include "evodyn/body/insect_features.hpp"

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "evodyn/base/error.hpp"
#include "evodyn/base/number_format.hpp"
#include "mjcf_edit.hpp"

namespace evodyn {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;
using mjcf_edit::describe;
using mjcf_edit::find_named;
using mjcf_edit::numbers_of;
using mjcf_edit::set_numbers;

constexpr char kSides[] = {'L', 'R'};

std::string label_of(char side, int segment) { return std::string(1, side) + std::to_string(segment); }

// "L1" for a value like "foot_L1": the naming convention puts a leg's LABEL
// (side letter + segment number) after the last underscore of every name it owns.
std::string leg_label_of(const char* value) {
  const std::string text = value;
  const auto underscore = text.rfind('_');
  if (underscore == std::string::npos || underscore == 0 || text.size() - underscore < 3) return {};
  const std::string label = text.substr(underscore + 1);
  if (label[0] != 'L' && label[0] != 'R') return {};
  for (std::size_t i = 1; i < label.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(label[i]))) return {};
  return label;
}

// The one leg an element's own attributes name, "" for none.
std::string leg_of(const XMLElement* element, const std::string& source) {
  std::set<std::string> labels;
  for (auto* a = element->FirstAttribute(); a; a = a->Next())
    if (auto label = leg_label_of(a->Value()); !label.empty()) labels.insert(label);
  if (labels.size() > 1)
    throw Error(source + ": " + describe(element) + " refers to several legs (" + *labels.begin() + ", " +
                *labels.rbegin() + "); only elements of a single leg can be regenerated");
  return labels.empty() ? std::string() : *labels.begin();
}

// Renames every "<name>_FROM" attribute value in the subtree to "<name>_TO".
void relabel(XMLElement* element, const std::string& from, const std::string& to) {
  for (auto* a = element->FirstAttribute(); a; a = a->Next()) {
    if (leg_label_of(a->Value()) != from) continue;
    std::string value = a->Value();
    value.replace(value.size() - from.size(), from.size(), to);
    element->SetAttribute(a->Name(), value.c_str());
  }
  for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement())
    relabel(child, from, to);
}

// The elements of one parent that belong to legs; they are replaced as a block
// by clones of the side's first leg, in the order left legs, then right legs.
struct LegBlock {
  XMLElement* parent = nullptr;
  XMLNode* insert_after = nullptr;  // null: at the front
  std::vector<XMLElement*> members;
  std::map<char, std::vector<XMLElement*>> templates;
};

// An element whose own attributes name a leg is a unit: cloned whole, not descended into.
void find_leg_blocks(XMLElement* parent, const std::string& source, std::vector<LegBlock>& blocks) {
  LegBlock block{parent};
  for (auto* child = parent->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string label = leg_of(child, source);
    if (label.empty()) {
      find_leg_blocks(child, source, blocks);
      continue;
    }
    if (block.members.empty()) block.insert_after = child->PreviousSibling();
    block.members.push_back(child);
    if (label.substr(1) == "1") block.templates[label[0]].push_back(child);
  }
  for (auto* member : block.members) {
    const char side = leg_of(member, source)[0];
    if (!block.templates.count(side))
      throw Error(source + ": " + describe(member) + " has no counterpart of leg " + label_of(side, 1) +
                  " to be regenerated from");
  }
  if (!block.members.empty()) blocks.push_back(block);
}

// Whether any body below `root` is a leg of `side` (leg_L2, ...), the first or not.
bool has_legs_on(const XMLElement* root, char side) {
  for (auto* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const char* name = child->Attribute("name");
    if (std::string(child->Name()) == "body" && name && leg_label_of(name).starts_with(side) &&
        std::string(name).rfind("leg_", 0) == 0)
      return true;
    if (has_legs_on(child, side)) return true;
  }
  return false;
}

class Generator {
 public:
  Generator(const std::string& xml, const std::string& source, const InsectVariation& variation)
      : source_(source), variation_(variation) {
    if (doc_.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
      throw Error(source + ": not valid XML: " + (doc_.ErrorStr() ? doc_.ErrorStr() : "parse error"));
    root_ = doc_.RootElement();
    if (!root_ || std::string(root_->Name()) != "mujoco") throw Error(source + ": the root element is not <mujoco>");
    torso_ = find_named(root_, "body", "torso");
    if (!torso_) throw Error(source + ": no body named torso");
    read_template_legs();
  }

  std::string run() {
    if (legs_per_side_ != template_legs_per_side_ && root_->FirstChildElement("keyframe"))
      throw Error(source_ + ": <keyframe> cannot be kept when the leg count changes (its qpos length would not match)");
    if (variation_.torso_mass) set_torso_mass(*variation_.torso_mass);
    if (variation_.velocity_decay) set_velocity_decay(*variation_.velocity_decay);
    std::vector<LegBlock> blocks;
    find_leg_blocks(root_, source_, blocks);
    for (const LegBlock& block : blocks) regenerate(block);
    if (variation_.stance_force || variation_.swing_acceleration || variation_.swing_speed) set_leg_dynamics();
    add_provenance_comment();
    tinyxml2::XMLPrinter printer;
    doc_.Print(&printer);
    return printer.CStr();
  }

 private:
  void read_template_legs() {
    for (const char side : kSides) {
      for (int segment = 1;; ++segment) {
        XMLElement* body = find_named(torso_, "body", "leg_" + label_of(side, segment));
        if (!body) break;
        hips_[side].push_back(numbers_of(body, "pos", 3, source_));
      }
      if (!hips_[side].empty()) continue;
      hips_.erase(side);
      if (has_legs_on(torso_, side))
        throw Error(source_ + ": no body leg_" + label_of(side, 1) + " (the template of the " +
                    (side == 'L' ? "left" : "right") + " legs)");
    }
    if (hips_.empty()) throw Error(source_ + ": no body leg_L1 or leg_R1 (the templates of the left and right legs)");
    if (hips_.size() == 2 && hips_['L'].size() != hips_['R'].size())
      throw Error(source_ + ": " + std::to_string(hips_['L'].size()) + " left legs but " +
                  std::to_string(hips_['R'].size()) + " right legs");
    template_legs_per_side_ = static_cast<int>(hips_.begin()->second.size());
    legs_per_side_ = variation_.legs_per_side.value_or(template_legs_per_side_);
    if (legs_per_side_ > 1 && template_legs_per_side_ == 1 && !variation_.hip_spacing)
      throw Error(source_ + ": the template has one leg per side; give a hip spacing to place " +
                  std::to_string(legs_per_side_));
    for (const auto& [segment, length] : variation_.segment_leg_length)
      if (segment > legs_per_side_)
        throw Error(source_ + ": leg length of segment " + std::to_string(segment) + ": the body has " +
                    std::to_string(legs_per_side_) + " legs per side");
  }

  // Where the hip of `segment` (1 = front) goes. Unvaried bodies keep every hip where the
  // template has it; otherwise hips are spaced evenly, about the template's centre.
  std::vector<double> hip_position(char side, int segment) const {
    const auto& template_hips = hips_.at(side);
    if (legs_per_side_ == template_legs_per_side_ && !variation_.hip_spacing && !variation_.hip_width)
      return template_hips[segment - 1];
    std::vector<double> pos = template_hips.front();
    const double front = template_hips.front()[0], back = template_hips.back()[0];
    const double centre = 0.5 * (front + back);
    if (legs_per_side_ == template_legs_per_side_ && !variation_.hip_spacing) {
      pos[0] = template_hips[segment - 1][0];
    } else {
      const double spacing =
          variation_.hip_spacing ? *variation_.hip_spacing
                                 : (legs_per_side_ > 1 ? (front - back) / (legs_per_side_ - 1) : 0.0);
      pos[0] = centre + spacing * (0.5 * (legs_per_side_ - 1) - (segment - 1));
    }
    if (variation_.hip_width) pos[1] = std::copysign(0.5 * *variation_.hip_width, pos[1] != 0.0 ? pos[1] : (side == 'L' ? 1.0 : -1.0));
    return pos;
  }

  void regenerate(const LegBlock& block) {
    // Clone first: the templates are members and are deleted with them.
    std::vector<XMLElement*> clones;
    for (const char side : kSides) {
      const auto it = block.templates.find(side);
      if (it == block.templates.end()) continue;
      for (int segment = 1; segment <= legs_per_side_; ++segment) {
        for (const XMLElement* original : it->second) {
          auto* clone = original->DeepClone(&doc_)->ToElement();
          relabel(clone, label_of(side, 1), label_of(side, segment));
          if (std::string(clone->Name()) == "body") shape_leg(clone, side, segment);
          clones.push_back(clone);
        }
      }
    }
    for (XMLElement* member : block.members) block.parent->DeleteChild(member);
    XMLNode* after = block.insert_after;
    for (XMLElement* clone : clones)
      after = after ? block.parent->InsertAfterChild(after, clone) : block.parent->InsertFirstChild(clone);
  }

  XMLElement* required(XMLElement* root, const char* tag, const std::string& name) const {
    XMLElement* e = find_named(root, tag, name);
    if (!e) throw Error(source_ + ": leg " + name.substr(name.rfind('_') + 1) + " has no " + tag + " named " + name);
    return e;
  }

  void shape_leg(XMLElement* leg, char side, int segment) {
    const std::string label = label_of(side, segment);
    if (std::string(leg->Attribute("name") ? leg->Attribute("name") : "") != "leg_" + label) return;
    set_numbers(leg, "pos", hip_position(side, segment));
    const auto segment_length = variation_.segment_leg_length.find(segment);
    if (segment_length != variation_.segment_leg_length.end())
      set_leg_length(leg, label, segment_length->second);
    else if (variation_.leg_length)
      set_leg_length(leg, label, *variation_.leg_length);
    if (variation_.hip_range) {
      XMLElement* hip = required(leg, "joint", "hip_" + label);
      hip->SetAttribute("limited", "true");
      set_numbers(hip, "range", {-*variation_.hip_range, *variation_.hip_range});
    }
    if (variation_.foot_mass) required(leg, "geom", "foot_" + label)->SetAttribute("mass", format_shortest(*variation_.foot_mass).c_str());
  }

  // The foot body sits at the leg's length from the hip; the leg's own geoms and
  // sites (e.g. the capsule from hip to foot) are stretched by the same factor.
  void set_leg_length(XMLElement* leg, const std::string& label, double length) {
    XMLElement* foot = required(leg, "body", "foot_" + label);
    std::vector<double> pos = numbers_of(foot, "pos", 3, source_);
    const double old_length = std::hypot(pos[0], pos[1], pos[2]);
    if (old_length == 0.0) throw Error(source_ + ": body foot_" + label + " sits at its hip: no leg direction to stretch");
    const double scale = length / old_length;
    for (double& v : pos) v *= scale;
    set_numbers(foot, "pos", pos);
    for (auto* part = leg->FirstChildElement(); part; part = part->NextSiblingElement()) {
      const std::string tag = part->Name();
      if (tag != "geom" && tag != "site") continue;
      for (const auto& [attribute, count] : {std::pair{"fromto", 6}, std::pair{"pos", 3}}) {
        if (!part->Attribute(attribute)) continue;
        std::vector<double> values = numbers_of(part, attribute, count, source_);
        for (double& v : values) v *= scale;
        set_numbers(part, attribute, values);
      }
    }
  }

  // The stance force is the motor's gear over the leg's length (the walker turns a stance leg's
  // command into a force at its hip); the swing's inertia is the hip's armature and its drag the
  // hip's damping, so acceleration and terminal speed are the gear over each. What an option does
  // not name keeps its physical value under a new gear.
  void set_leg_dynamics() {
    for (const auto& side_hips : hips_) {
      const char side = side_hips.first;
      for (int segment = 1; segment <= legs_per_side_; ++segment) {
        const std::string label = label_of(side, segment);
        XMLElement* motor = find_named(root_, "motor", "swing_" + label);
        if (!motor) throw Error(source_ + ": leg " + label + " has no motor named swing_" + label);
        XMLElement* hip = required(torso_, "joint", "hip_" + label);
        const double old_gear = numbers_of(motor, "gear", 1, source_)[0];
        const double armature = hip->DoubleAttribute("armature", 0.0);
        const double damping = hip->DoubleAttribute("damping", 0.0);
        if (old_gear <= 0.0 || armature <= 0.0)
          throw Error(source_ + ": leg " + label + " needs a positive motor gear and hip armature to vary its dynamics");
        const std::vector<double> foot = numbers_of(required(torso_, "body", "foot_" + label), "pos", 3, source_);
        const double length = std::hypot(foot[0], foot[1], foot[2]);
        const double gear = variation_.stance_force ? *variation_.stance_force * length : old_gear;
        const double acceleration = variation_.swing_acceleration.value_or(old_gear / armature);
        const double speed = variation_.swing_speed.value_or(damping > 0.0 ? old_gear / damping : 0.0);
        set_numbers(motor, "gear", {gear});
        hip->SetAttribute("armature", format_shortest(gear / acceleration).c_str());
        hip->SetAttribute("damping", format_shortest(speed > 0.0 ? gear / speed : 0.0).c_str());
      }
    }
  }

  void set_torso_mass(double mass) {
    XMLElement* geom = nullptr;
    int geoms = 0;
    for (auto* g = torso_->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom")) {
      ++geoms;
      if (g->Attribute("name", "torso")) geom = g;
    }
    if (!geom && geoms == 1) geom = torso_->FirstChildElement("geom");
    if (!geom) throw Error(source_ + ": body torso needs one geom (or a geom named torso) to carry the torso mass");
    geom->SetAttribute("mass", format_shortest(mass).c_str());
  }

  void set_velocity_decay(double damping) {
    XMLElement* slide = find_named(torso_, "joint", "torso_x");
    if (!slide) throw Error(source_ + ": body torso has no joint named torso_x to carry the velocity decay");
    slide->SetAttribute("damping", format_shortest(damping).c_str());
  }

  void add_provenance_comment() {
    std::string what;
    auto note = [&](const char* key, const auto& value) {
      if (!value) return;
      if (!what.empty()) what += ", ";
      what += key;
      what += ' ';
      what += format_shortest(static_cast<double>(*value));
    };
    note("legs per side", variation_.legs_per_side);
    note("leg length", variation_.leg_length);
    for (const auto& [segment, length] : variation_.segment_leg_length)
      note(("leg length of segment " + std::to_string(segment)).c_str(), std::optional<double>(length));
    note("hip spacing", variation_.hip_spacing);
    note("hip width", variation_.hip_width);
    note("torso mass", variation_.torso_mass);
    note("velocity decay", variation_.velocity_decay);
    note("foot mass", variation_.foot_mass);
    note("hip range", variation_.hip_range);
    note("stance force", variation_.stance_force);
    note("swing acceleration", variation_.swing_acceleration);
    note("swing speed", variation_.swing_speed);
    const std::string text = " Generated by `evodyn body` from " + source_ + (what.empty() ? "" : " with " + what) +
                             "; every leg is a copy of L1 or R1. ";
    doc_.InsertFirstChild(doc_.NewComment(text.c_str()));
  }

  std::string source_;
  InsectVariation variation_;
  XMLDocument doc_;
  XMLElement* root_ = nullptr;
  XMLElement* torso_ = nullptr;
  std::map<char, std::vector<std::vector<double>>> hips_;  // side -> hip position of each template leg
  int template_legs_per_side_ = 0;
  int legs_per_side_ = 0;
};

}  // namespace

void check_variation(const InsectVariation& v) {
  if (v.legs_per_side && (*v.legs_per_side < 1 || *v.legs_per_side > kMaxLegsPerSide))
    throw Error("--legs: legs per side must be in 1.." + std::to_string(kMaxLegsPerSide) + ", got " +
                std::to_string(*v.legs_per_side));
  for (const auto& [segment, length] : v.segment_leg_length)
    if (segment < 1 || segment > kMaxLegsPerSide)
      throw Error("leg length of segment " + std::to_string(segment) + ": segments are numbered 1.." +
                  std::to_string(kMaxLegsPerSide) + " from the front");
  for (const auto& feature : insect_features())
    if (const auto value = feature.get(v))
      if (const std::string problem = feature_value_problem(feature, *value); !problem.empty())
        throw Error(feature.option + ": " + problem);
}

std::string generate_insect(const std::string& template_xml, const std::string& source,
                            const InsectVariation& variation) {
  check_variation(variation);
  return Generator(template_xml, source, variation).run();
}

}  // namespace evodyn

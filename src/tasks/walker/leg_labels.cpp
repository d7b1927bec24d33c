#include "evodyn/tasks/walker/leg_labels.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

// "L2" -> ('L', 2); anything else is not a leg label.
bool parse_label(const std::string& label, char& side, int& segment) {
  if (label.size() < 2 || (label[0] != 'L' && label[0] != 'R')) return false;
  if (!std::all_of(label.begin() + 1, label.end(), [](unsigned char c) { return std::isdigit(c); })) return false;
  side = label[0];
  segment = std::stoi(label.substr(1));
  return true;
}

}  // namespace

std::vector<LegLabel> find_leg_labels(const mjModel* m, const std::string& source) {
  auto check = [&](bool ok, const std::string& name, const std::string& problem) {
    if (!ok) throw Error(source + ": " + name + ": " + problem);
  };
  std::map<std::pair<char, int>, std::string> labels;
  for (int b = 0; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (!name || std::string(name).rfind("leg_", 0) != 0) continue;
    char side;
    int segment;
    const std::string label = std::string(name).substr(4);
    check(parse_label(label, side, segment), name, "leg bodies are named leg_<L|R><segment>, e.g. leg_L1");
    check(labels.emplace(std::pair{side, segment}, label).second, name, "two legs share this side and segment");
  }
  check(!labels.empty(), "torso", "the body has no legs (bodies named leg_L1, leg_R1, ...)");
  std::vector<LegLabel> legs;
  for (const auto& [key, label] : labels) legs.push_back({label, key.first, key.second});
  return legs;
}

LegNeighbours leg_neighbours(const std::vector<LegLabel>& legs) {
  LegNeighbours pairs;
  const int n = static_cast<int>(legs.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (legs[a].side != legs[b].side && legs[a].segment == legs[b].segment) pairs.crossbody.emplace_back(a, b);
      // Legs of one side are sorted by segment, so adjacent means consecutive indices.
      if (legs[a].side == legs[b].side && b == a + 1) pairs.intersegmental.emplace_back(a, b);
    }
  }
  return pairs;
}

}  // namespace evodyn

#include "evodyn/replay.hpp"

#include <map>

#include "evodyn/error.hpp"

namespace evodyn {
namespace {

std::map<std::string, ReplayFunction>& registry() {
  static std::map<std::string, ReplayFunction> replays;
  return replays;
}

}  // namespace

ReplayRegistrar::ReplayRegistrar(std::string task_name, ReplayFunction replay) {
  registry()[std::move(task_name)] = std::move(replay);
}

const ReplayFunction& find_replay(const std::string& task_name) {
  auto it = registry().find(task_name);
  if (it == registry().end()) throw Error("task '" + task_name + "' has no replay");
  return it->second;
}

}  // namespace evodyn

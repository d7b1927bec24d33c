#pragma once
// Finding a body's parts by the names its naming convention gives them, so that an edited MJCF
// runs without a code change. Every error is one line naming the file, the part and the MJCF
// whose header states the convention.
#include <mujoco/mujoco.h>

#include <string>

namespace evodyn {

class PartNames {
 public:
  // convention: the shipped MJCF whose header states the names (e.g. "mjcf/insect.xml").
  PartNames(const mjModel* model, std::string source, std::string convention)
      : model_(model), source_(std::move(source)), convention_(std::move(convention)) {}

  // The id of the part `name` of `type` ("joint", "body", ... in `what`), or an Error.
  int require(mjtObj type, const std::string& name, const char* what) const;
  // An Error "<source>: <name>: <problem>" unless `ok`.
  void check(bool ok, const std::string& name, const std::string& problem) const;
  // The custom numeric `name`, which the convention requires.
  double numeric(const char* name) const;

 private:
  const mjModel* model_;
  std::string source_;
  std::string convention_;
};

}  // namespace evodyn

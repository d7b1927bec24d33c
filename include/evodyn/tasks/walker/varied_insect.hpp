#pragma once
// Insect MJCF from the body generator (body/insect_generator.hpp), checked to run as a walker:
// MuJoCo compiles it and the walker reads legs from it.
#include <filesystem>
#include <string>
#include <vector>

#include "evodyn/body/insect_generator.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/walker/body.hpp"

namespace evodyn {

struct CompiledInsect {
  ModelPtr model;
  InsectLayout layout;
};

// Compiles insect MJCF text and reads its legs; Error names `name`. MuJoCo sees the text as the
// file `as_file` (includes and assets resolve beside it).
CompiledInsect compile_insect(const std::string& xml, const std::string& name, const std::filesystem::path& as_file);

struct VariedInsect {
  std::string xml;
  std::vector<std::string> legs;  // the labels the walker task finds, in body order
};

// `evodyn body`: the varied insect from the MJCF file `from` (a bare name such as insect.xml
// is looked up among the shipped files), checked to load in MuJoCo and to read as a walker
// with legs, or, from the 3-D insect (insect3d.xml: a free torso), as a walker3d body; `out`
// names it in errors. Nothing is written.
VariedInsect make_varied_insect(const std::string& from, const InsectVariation& variation, const std::string& out);

}  // namespace evodyn

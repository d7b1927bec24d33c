#pragma once
// Loading MJCF models with MuJoCo's error and warning handlers replaced once per
// process: errors become evodyn::Error exceptions (never "Press Enter" or exit),
// warnings are counted instead of being written to MUJOCO_LOG.TXT.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>

#include "evodyn/base/fingerprint.hpp"
#include "evodyn/eval/task.hpp"

namespace evodyn {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;
// A compiled model that many episodes read and none writes.
using SharedModel = std::shared_ptr<const mjModel>;

void install_mujoco_handlers();
std::size_t mujoco_warning_count();
// The MuJoCo release this program runs on (mj_versionString(), e.g. "2.2.2").
const char* mujoco_version();

// Resolves a model path: as given if it exists, else a bare name in the shipped mjcf/ folder
// (base/data_dir.hpp).
std::filesystem::path resolve_model_path(const std::string& path);
// Compiles an MJCF file into a model of the caller's own.
ModelPtr load_model(const std::string& path);
// Compiles MJCF text; `name` labels errors. MuJoCo sees the text as the file `as_file`, so
// includes and assets resolve relative to that file's folder.
ModelPtr load_model_from_string(const std::string& xml, const std::string& name,
                                const std::filesystem::path& as_file = "model.xml");

// Geoms of this group are display-only, MuJoCo's usual convention for visual geoms:
// floors, walls and markers that never collide and carry no mass.
inline constexpr int kDisplayGeomGroup = 2;
// The model at `path` without its display-only geoms (those with an explicit
// group="2"): a simulation that never looks at them skips their kinematics every step,
// while the renderer draws the full model from load_model.
ModelPtr load_simulation_model(const std::string& path);
// The same of MJCF text (a body made for a genome), compiled as load_model_from_string does.
ModelPtr load_simulation_model_from_string(const std::string& xml, const std::string& name,
                                           const std::filesystem::path& as_file = "model.xml");

// The compiled model of an MJCF file, shared: a process compiles each file once and hands the
// same model to every later request for the same text (same resolved path, same bytes), so an
// evaluator's workers, the final re-scoring and a replay share one compilation.
SharedModel shared_model(const std::string& path);
// As shared_model, without the display-only geoms (load_simulation_model).
SharedModel shared_simulation_model(const std::string& path);
// MJCF compilations this process has made (tests count them).
std::size_t mjcf_compilations();

ModelPtr copy_model(const mjModel* model);
DataPtr make_data(const mjModel* model);

// Adds the compiled model as MuJoCo saves it (MJB): every number the simulation reads and
// none of the file's comments or layout.
void add_model(Fingerprint& fingerprint, const mjModel* model);

// Reads a <custom><numeric name=...> value, or `fallback` when the model has none.
double custom_numeric(const mjModel* model, const char* name, double fallback);

}  // namespace evodyn

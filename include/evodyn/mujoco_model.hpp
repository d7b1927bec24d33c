#pragma once
// Loading MJCF models with MuJoCo's error and warning handlers replaced once per
// process: errors become evodyn::Error exceptions (never "Press Enter" or exit),
// warnings are counted instead of being written to MUJOCO_LOG.TXT.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>

namespace evodyn {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

void install_mujoco_handlers();
std::size_t mujoco_warning_count();

// Resolves a model path: as given if it exists, else relative to the shipped mjcf/ folder.
std::filesystem::path resolve_model_path(const std::string& path);
ModelPtr load_model(const std::string& path);
ModelPtr load_model_from_string(const std::string& xml, const std::string& name);
ModelPtr copy_model(const mjModel* model);
DataPtr make_data(const mjModel* model);

// Reads a <custom><numeric name=...> value, or `fallback` when the model has none.
double custom_numeric(const mjModel* model, const char* name, double fallback);

}  // namespace evodyn

#include "evodyn/sim/mujoco_model.hpp"

#include <atomic>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "evodyn/base/data_dir.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/base/read_file.hpp"

namespace evodyn {
namespace {

std::atomic<std::size_t> warnings{0};
std::atomic<std::size_t> compilations{0};

// MuJoCo 2.2's XML compiler keeps its state in globals and swaps the process's error handlers
// while it runs, so two compilations at once (genomes' bodies built by several workers) would
// race: compilations take turns.
std::mutex compiler_turn;

// The virtual file system of compilations from memory, which take their turns on it: a 2 MB
// struct that, made afresh for every body, cost more in page faults than the compilation.
mjVFS& compiler_vfs() {
  static const auto vfs = std::make_unique<mjVFS>();
  return *vfs;
}

void throw_on_error(const char* message) { throw Error(std::string("MuJoCo: ") + message); }
void count_warning(const char*) { warnings.fetch_add(1, std::memory_order_relaxed); }

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_on_error;
    mju_user_warning = count_warning;
  });
}

std::size_t mujoco_warning_count() { return warnings.load(); }

const char* mujoco_version() { return mj_versionString(); }

std::filesystem::path resolve_model_path(const std::string& path) {
  std::filesystem::path given(path);
  if (std::filesystem::exists(given)) return given;
  if (!given.has_parent_path()) {
    const std::filesystem::path shipped = data_dir() / "mjcf" / given.filename();
    if (std::filesystem::exists(shipped)) return shipped;
  }
  throw Error(path + ": model file not found");
}

ModelPtr load_model(const std::string& path) {
  install_mujoco_handlers();
  const std::filesystem::path resolved = resolve_model_path(path);
  char error[1000] = "";
  mjModel* m = nullptr;
  compilations.fetch_add(1, std::memory_order_relaxed);
  try {
    const std::lock_guard turn(compiler_turn);
    m = mj_loadXML(resolved.c_str(), nullptr, error, sizeof error);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  if (!m) throw Error(path + ": " + error);
  return ModelPtr(m);
}

ModelPtr load_model_from_string(const std::string& xml, const std::string& name, const std::filesystem::path& as_file) {
  install_mujoco_handlers();
  const std::string file = as_file.string();
  char error[1000] = "";
  mjModel* m = nullptr;
  compilations.fetch_add(1, std::memory_order_relaxed);
  {
    const std::lock_guard turn(compiler_turn);
    mjVFS& vfs = compiler_vfs();
    mj_defaultVFS(&vfs);
    if (mj_makeEmptyFileVFS(&vfs, file.c_str(), static_cast<int>(xml.size())) != 0)
      throw Error(name + ": cannot stage the model in MuJoCo's virtual file system");
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, file.c_str())], xml.data(), xml.size());
    try {
      m = mj_loadXML(file.c_str(), &vfs, error, sizeof error);
    } catch (const Error& e) {
      mj_deleteVFS(&vfs);
      throw Error(name + ": " + e.what());
    }
    mj_deleteVFS(&vfs);
  }
  if (!m) throw Error(name + ": " + error);
  return ModelPtr(m);
}

namespace {

SharedModel shared(const std::string& path, bool simulation_only) {
  static std::mutex mutex;
  static std::map<std::string, SharedModel> compiled;
  const std::filesystem::path resolved = std::filesystem::absolute(resolve_model_path(path));
  const std::string key = std::string(simulation_only ? "simulation:" : "display:") + resolved.string() + '\0' +
                          read_file(resolved);
  std::lock_guard lock(mutex);
  auto& model = compiled[key];
  if (!model) model = simulation_only ? load_simulation_model(path) : load_model(path);
  return model;
}

}  // namespace

SharedModel shared_model(const std::string& path) { return shared(path, false); }
SharedModel shared_simulation_model(const std::string& path) { return shared(path, true); }
std::size_t mjcf_compilations() { return compilations.load(); }

ModelPtr copy_model(const mjModel* model) {
  install_mujoco_handlers();
  return ModelPtr(mj_copyModel(nullptr, model));
}

void add_model(Fingerprint& fingerprint, const mjModel* model) {
  std::vector<unsigned char> mjb(static_cast<std::size_t>(mj_sizeModel(model)));
  mj_saveModel(model, nullptr, mjb.data(), static_cast<int>(mjb.size()));
  fingerprint.add(mjb.data(), mjb.size());
}

DataPtr make_data(const mjModel* model) {
  install_mujoco_handlers();
  return DataPtr(mj_makeData(model));
}

double custom_numeric(const mjModel* model, const char* name, double fallback) {
  const int id = mj_name2id(model, mjOBJ_NUMERIC, name);
  if (id < 0) return fallback;
  return model->numeric_data[model->numeric_adr[id]];
}

}  // namespace evodyn

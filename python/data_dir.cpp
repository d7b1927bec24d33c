// base/data_dir.hpp looks for share/evodyn beside the running program's bin/, which for a Python
// module is the interpreter's; the module knows where it lies itself.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "bindings.hpp"

namespace evodyn::python {

void find_shipped_files() {
  if (const char* given = std::getenv("EVODYN_DATA_DIR"); given && *given) return;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&find_shipped_files), &info) == 0 || !info.dli_fname) return;
  const std::filesystem::path module_dir = std::filesystem::path(info.dli_fname).parent_path();
  for (const auto& candidate : {module_dir / ".." / "share" / "evodyn", module_dir / EVODYN_INSTALLED_DATA_DIR}) {
    std::error_code error;
    if (std::filesystem::is_directory(candidate, error)) {
      ::setenv("EVODYN_DATA_DIR", std::filesystem::weakly_canonical(candidate).c_str(), 0);
      return;
    }
  }
}

}  // namespace evodyn::python

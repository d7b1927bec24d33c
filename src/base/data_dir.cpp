#include "evodyn/base/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace evodyn {

std::filesystem::path data_dir() {
  if (const char* given = std::getenv("EVODYN_DATA_DIR"); given && *given) return given;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return "share/evodyn";
  return program.parent_path().parent_path() / "share" / "evodyn";
}

}  // namespace evodyn

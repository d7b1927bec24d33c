#include "evodyn/base/read_file.hpp"

#include <fstream>
#include <sstream>

#include "evodyn/base/error.hpp"

namespace evodyn {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace evodyn

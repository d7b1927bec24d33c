#pragma once
#include <filesystem>
#include <string>

namespace evodyn {

// The whole file as bytes; throws Error naming the path when it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace evodyn

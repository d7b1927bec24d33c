#pragma once
#include <filesystem>

namespace evodyn {

// The folder of evodyn's shipped files (mjcf/, configs/): $EVODYN_DATA_DIR when set, else
// share/evodyn beside the running program's bin/ folder. The build tree and an installed tree
// both have that shape, so no source path is compiled in.
std::filesystem::path data_dir();

}  // namespace evodyn

#pragma once
// The folder a new run goes into, checked before any work starts: a file, a path through a
// file, or a folder that already holds a run's files is refused, naming it. An empty folder,
// or one holding only files a run does not write, is fine.
#include <filesystem>

namespace evodyn {

// Throws Error naming `dir` (and how to continue the run it holds, if any).
void check_new_run_folder(const std::filesystem::path& dir);

}  // namespace evodyn

#include "evodyn/run/run_folder.hpp"

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

// What a run writes into its folder; a new run would overwrite or mix with any of them.
constexpr const char* kRunFiles[] = {"checkpoint.json", "log.csv", "result.json", "best.json", "structures.json",
                                     "config.toml", "dpe.log", "lineage.csv", "fitness.png"};

// The nearest part of `dir` that exists, or an empty path when none does (a relative path).
fs::path existing_ancestor(const fs::path& dir) {
  std::error_code error;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::symlink_status(p, error).type() != fs::file_type::not_found) return p;
    if (p == p.parent_path()) break;
  }
  return {};
}

}  // namespace

void check_new_run_folder(const fs::path& dir) {
  const fs::path ancestor = existing_ancestor(dir);
  std::error_code error;
  if (!ancestor.empty() && !fs::is_directory(ancestor, error)) {
    if (ancestor == dir) throw Error(dir.string() + ": is a file, not a run folder; choose another --out");
    throw Error(dir.string() + ": cannot create the run folder: " + ancestor.string() + " is a file, not a folder");
  }
  if (ancestor != dir) return;  // the folder is still to be made
  if (fs::exists(dir / "checkpoint.json", error))
    throw Error(dir.string() + ": already holds a run; continue it with --resume " + dir.string() +
                " or choose another --out");
  for (const char* name : kRunFiles)
    if (fs::exists(dir / name, error))
      throw Error(dir.string() + ": already holds files of a run (" + name +
                  ") but no checkpoint that --resume could continue; choose another --out");
}

}  // namespace evodyn

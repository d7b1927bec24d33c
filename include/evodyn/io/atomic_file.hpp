#pragma once
// Output files are written to a temporary sibling and renamed into place, so a
// reader (or a resumed run) never sees a half-written file.
#include <filesystem>
#include <string_view>

namespace evodyn {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents);
// Creates an output folder and its parents; an Error names the folder when it cannot.
void create_output_folder(const std::filesystem::path& dir);

}  // namespace evodyn

#pragma once
// Output files are written to a temporary sibling and renamed into place, so a
// reader (or a resumed run) never sees a half-written file.
#include <filesystem>
#include <string_view>

namespace evodyn {

// An Error names the file and the system's reason ("No space left on device", "File too large");
// the temporary is removed and a previous file of that name is left as it was.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);
// A write past the file-size limit (ulimit -f) raises SIGXFSZ, whose default action kills the
// process mid-write. Ignored, the write fails with EFBIG and is reported like a full disk.
// Process-wide, and inherited by the children started later (ffmpeg, gnuplot).
void report_writes_past_file_size_limit();
// Creates an output folder and its parents; an Error names the folder when it cannot.
void create_output_folder(const std::filesystem::path& dir);

}  // namespace evodyn

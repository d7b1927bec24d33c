// Figures are drawn by a gnuplot child process reading a script and data files
// from a private temporary folder. Every user string reaches gnuplot inside a
// single-quoted literal (quotes doubled, newlines removed) or is checked against
// a whitelist, so titles and colours cannot inject commands.
#include "evodyn/io/plot.hpp"

#include "evodyn/base/pending_file.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/base/number_format.hpp"
#include "evodyn/base/read_file.hpp"

extern char** environ;

namespace evodyn {
namespace {

namespace fs = std::filesystem;

// A gnuplot single-quoted string literal: only '' is special inside one.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string checked_style(const std::string& style) {
  const bool plain = !style.empty() && std::all_of(style.begin(), style.end(), [](unsigned char c) {
    return std::islower(c) != 0;
  });
  if (!plain) throw Error("plot: series style '" + style + "' is not a gnuplot style name");
  return style;
}

// Removes the folder on every exit path, including exceptions, and on a second signal.
class TemporaryFolder {
 public:
  TemporaryFolder() : path_(created_folder()), pending_(path_, PendingKind::folder) {}
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  static fs::path created_folder() {
    std::string pattern = (fs::temp_directory_path() / "evodyn-plot-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw Error("plot: cannot create a temporary folder in " +
                                                fs::temp_directory_path().string());
    return pattern;
  }

  fs::path path_;
  PendingFile pending_;
};

// Runs `gnuplot script` with stdout and stderr captured in `log`; returns the exit status.
int run_gnuplot(const fs::path& script, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string program = "gnuplot", argument = script.string();
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string first_error_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    last = line;
    if (line.find("error") != std::string::npos || line.find("rror:") != std::string::npos) return line;
  }
  return last.empty() ? "gnuplot failed without a message" : last;
}

void write_series_data(const fs::path& file, const Series& s) {
  if (s.x.size() != s.y.size())
    throw Error("plot: series '" + s.title + "' has " + std::to_string(s.x.size()) + " x and " +
                std::to_string(s.y.size()) + " y values");
  std::string text;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    text += format_shortest(s.x[i]) + " " + format_shortest(s.y[i]) + "\n";
  write_file_atomically(file, text);
}

// A panel made only of boxes and circles still needs ranges to draw them in.
std::pair<double, double> object_extent(const Figure& f, bool along_x) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Box& b : f.boxes) {
    lo = std::min({lo, along_x ? b.x0 : b.y0, along_x ? b.x1 : b.y1});
    hi = std::max({hi, along_x ? b.x0 : b.y0, along_x ? b.x1 : b.y1});
  }
  for (const Circle& c : f.circles) {
    lo = std::min(lo, (along_x ? c.x : c.y) - c.r);
    hi = std::max(hi, (along_x ? c.x : c.y) + c.r);
  }
  if (!(lo < hi)) return {0.0, 1.0};
  return {lo, hi};
}

void write_panel(std::ostream& gp, const Figure& f, std::size_t panel, const fs::path& folder) {
  // Settings persist between multiplot panels, so each panel starts from a clean slate.
  gp << "unset object\nunset logscale\nset size noratio\nset autoscale\nset ytics autofreq\n"
        "set key noautotitle\n";
  gp << "set title " << quoted(f.title) << "\nset xlabel " << quoted(f.xlabel) << "\nset ylabel "
     << quoted(f.ylabel) << "\n";
  if (f.log_y) gp << "set logscale y\n";
  if (f.equal_axes) gp << "set size ratio -1\n";
  const bool has_points = std::any_of(f.series.begin(), f.series.end(), [](const Series& s) { return !s.x.empty(); });
  auto xrange = f.xrange, yrange = f.yrange;
  if (!has_points) {
    if (!xrange) xrange = object_extent(f, true);
    if (!yrange) yrange = object_extent(f, false);
  }
  if (xrange) gp << "set xrange [" << format_shortest(xrange->first) << ":" << format_shortest(xrange->second) << "]\n";
  if (yrange) gp << "set yrange [" << format_shortest(yrange->first) << ":" << format_shortest(yrange->second) << "]\n";
  if (!f.ytic_labels.empty()) {
    gp << "set ytics (";
    for (std::size_t i = 0; i < f.ytic_labels.size(); ++i)
      gp << (i ? ", " : "") << quoted(f.ytic_labels[i]) << " " << i;
    gp << ")\n";
  }
  int object = 1;
  for (const Box& b : f.boxes)
    gp << "set object " << object++ << " rect from " << format_shortest(b.x0) << "," << format_shortest(b.y0)
       << " to " << format_shortest(b.x1) << "," << format_shortest(b.y1) << " back fc rgb " << quoted(b.color)
       << " fs solid 1.0 noborder\n";
  for (const Circle& c : f.circles)
    gp << "set object " << object++ << " circle at " << format_shortest(c.x) << "," << format_shortest(c.y)
       << " size first " << format_shortest(c.r) << " back fc rgb " << quoted(c.color)
       << (c.filled ? " fs solid 1.0 noborder\n" : " fs empty border lc rgb " + quoted(c.color) + "\n");

  std::vector<std::string> plots;
  for (std::size_t k = 0; k < f.series.size(); ++k) {
    const Series& s = f.series[k];
    if (s.x.empty()) continue;
    const fs::path data = folder / ("panel" + std::to_string(panel) + "_series" + std::to_string(k) + ".dat");
    write_series_data(data, s);
    std::ostringstream item;
    item << quoted(data.string()) << " using 1:2 with " << checked_style(s.style) << " lw "
         << format_shortest(s.width);
    if (!s.color.empty()) item << " lc rgb " << quoted(s.color);
    item << (s.title.empty() ? " notitle" : " title " + quoted(s.title));
    plots.push_back(item.str());
  }
  if (plots.empty()) plots.push_back("NaN notitle");
  gp << "plot ";
  for (std::size_t k = 0; k < plots.size(); ++k) gp << (k ? ", \\\n     " : "") << plots[k];
  gp << "\n";
}

// A PNG file ends with its IEND chunk. gnuplot does not notice when the system refuses its
// writes (a full disk, the file-size limit) and exits 0 over a truncated file.
bool is_whole_png(const std::string& bytes) {
  static constexpr char kEnd[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', '\xae', 'B', '`', '\x82'};
  return bytes.size() > sizeof kEnd && bytes.compare(bytes.size() - sizeof kEnd, sizeof kEnd, kEnd, sizeof kEnd) == 0;
}

}  // namespace

bool gnuplot_available() {
  static const bool available = [] {
    const TemporaryFolder folder;
    const fs::path script = folder.path() / "probe.gp";
    write_file_atomically(script, "set terminal pngcairo\n");
    return run_gnuplot(script, folder.path() / "probe.log") == 0;
  }();
  return available;
}

void save_png(const fs::path& path, const std::vector<Figure>& panels, int width, int height) {
  if (panels.empty()) throw Error(path.string() + ": a figure needs at least one panel");
  if (width <= 0 || height <= 0) throw Error(path.string() + ": figure size must be positive");
  const fs::path folder_of_output = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder_of_output))
    throw Error(path.string() + ": cannot write figure: folder " + folder_of_output.string() + " does not exist");
  if (!gnuplot_available()) throw Error(path.string() + ": cannot draw figures: gnuplot (with pngcairo) not found");

  // gnuplot draws into the temporary folder; evodyn writes the output itself, so a refused
  // write names the output and the system's reason as every other output does.
  const TemporaryFolder folder;
  const fs::path drawn = folder.path() / "figure.png";
  std::ostringstream gp;
  gp << "set terminal pngcairo noenhanced size " << width << "," << height << "\n";
  gp << "set output " << quoted(drawn.string()) << "\n";
  if (panels.size() > 1) gp << "set multiplot layout " << panels.size() << ",1\n";
  for (std::size_t p = 0; p < panels.size(); ++p) write_panel(gp, panels[p], p, folder.path());
  if (panels.size() > 1) gp << "unset multiplot\n";
  gp << "set output\n";

  const fs::path script = folder.path() / "figure.gp";
  const fs::path log = folder.path() / "gnuplot.log";
  write_file_atomically(script, gp.str());
  const int status = run_gnuplot(script, log);
  std::error_code ignored;
  if (status != 0 || !fs::exists(drawn) || fs::file_size(drawn, ignored) == 0)
    throw Error(path.string() + ": gnuplot: " + first_error_line(log));
  const std::string png = read_file(drawn);
  if (!is_whole_png(png))
    throw Error(path.string() + ": gnuplot's drawing came out truncated (is " + folder.path().parent_path().string() +
                " full, or the file-size limit too low?)");
  write_file_atomically(path, png);
}

void save_png(const fs::path& path, const Figure& figure) {
  save_png(path, std::vector<Figure>{figure}, figure.width, figure.height);
}

}  // namespace evodyn

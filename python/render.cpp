// evodyn.render: films a trial of a saved genome off-screen as `evodyn render` does, and hands
// the frames to Python as one numpy array (frames x height x width x 3, uint8), with the files
// of the CLI when an output folder is given.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/render/render_episode.hpp"

namespace evodyn::python {
namespace {

namespace fs = std::filesystem;

// Above this the frames would not fit a notebook's memory comfortably; the message says how to ask
// for fewer.
constexpr double kMaxFrameBytes = 2.0 * (1u << 30);

// Keeps `wanted` frames spread evenly over the film (all of them when wanted is empty).
class KeptFrames final : public FrameSink {
 public:
  KeptFrames(std::optional<int> wanted, int width, int height) : wanted_(wanted), width_(width), height_(height) {}

  void begin(int frames) override {
    const int kept = wanted_ ? std::min(*wanted_, frames) : frames;
    const double bytes = static_cast<double>(kept) * width_ * height_ * 3;
    if (bytes > kMaxFrameBytes)
      throw Error("render: " + std::to_string(kept) + " frames of " + std::to_string(width_) + "x" +
                  std::to_string(height_) + " would take " + std::to_string(static_cast<int>(bytes / (1u << 20))) +
                  " MiB; pass keep=N, a shorter duration, a higher speed or smaller frames");
    for (int i = 0; i < kept; ++i)
      indices_.push_back(kept == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(i) * (frames - 1) / (kept - 1))));
    pixels_.resize(static_cast<std::size_t>(bytes));
  }

  void frame(int index, const RgbImage& image) override {
    const std::size_t size = image.pixels.size();
    for (std::size_t slot = 0; slot < indices_.size(); ++slot)
      if (indices_[slot] == index) std::copy(image.pixels.begin(), image.pixels.end(), pixels_.begin() + slot * size);
  }

  py::array_t<std::uint8_t> array() const {
    py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(indices_.size()), static_cast<py::ssize_t>(height_),
                                 static_cast<py::ssize_t>(width_), py::ssize_t{3}});
    std::copy(pixels_.begin(), pixels_.end(), a.mutable_data());
    return a;
  }
  const std::vector<int>& indices() const { return indices_; }

 private:
  std::optional<int> wanted_;
  int width_, height_;
  std::vector<int> indices_;
  std::vector<std::uint8_t> pixels_;
};

py::object path_or_none(const std::optional<fs::path>& path) {
  return path ? py::cast(path->string()) : py::none();
}

}  // namespace

void bind_render(py::module_& m) {
  m.def(
      "render",
      [](const Genome& genome, std::optional<fs::path> out, int trial, std::uint64_t seed, bool lesion, int width,
         int height, double fps, double speed, double duration, std::optional<int> keep, int frames_every, bool video,
         int filmstrip_frames, bool label, bool trail, bool grid, std::string track,
         std::optional<double> camera_distance, std::optional<double> azimuth, std::optional<double> elevation,
         bool shadows, int multisamples, int render_threads) {
        if (keep && *keep < 1) throw py::value_error("keep must be at least 1");
        if (width < 1 || height < 1) throw py::value_error("width and height must be positive");
        GenomeRecord record = genome.record;
        if (lesion) switch_sensors_off(record.config, "lesion");
        const RenderSettings render{.width = width, .height = height, .render_threads = render_threads,
                                    .shadows = shadows, .multisamples = multisamples, .floor_grid = grid};
        const CameraSettings camera{.track = std::move(track), .distance = camera_distance, .azimuth = azimuth,
                                    .elevation = elevation};
        const FilmSettings film{.fps = fps, .speed = speed, .duration = duration, .frames_every = frames_every,
                                .video = video, .filmstrip_frames = filmstrip_frames, .time_label = label,
                                .trail = trail};
        KeptFrames kept(keep, width, height);
        FilmSummary summary;
        const std::vector<TaskKind> catalog = task_catalog();
        {
          py::gil_scoped_release filming;
          const auto model = load_task_model(record.config, catalog);
          summary = render_episode(*model, record.parameters, seed, trial, render, camera, film, out.value_or(fs::path{}),
                                   &kept);
        }
        std::vector<double> times;
        for (int index : kept.indices()) times.push_back(index * speed / fps);
        py::dict film_dict;
        film_dict["frames"] = kept.array();
        film_dict["times"] = py::array_t<double>(static_cast<py::ssize_t>(times.size()), times.data());
        film_dict["frame_count"] = summary.frames;
        film_dict["filmed_time"] = summary.filmed_time;
        film_dict["video"] = path_or_none(summary.video);
        film_dict["filmstrip"] = path_or_none(summary.filmstrip);
        film_dict["png_frames"] = summary.png_frames;
        return film_dict;
      },
      py::arg("genome"), py::kw_only(), py::arg("out") = py::none(), py::arg("trial") = 0, py::arg("seed") = 1,
      py::arg("lesion") = false, py::arg("width") = 640, py::arg("height") = 480, py::arg("fps") = 30.0,
      py::arg("speed") = 1.0, py::arg("duration") = 0.0, py::arg("keep") = py::none(), py::arg("frames_every") = 10,
      py::arg("video") = true, py::arg("filmstrip_frames") = 8, py::arg("label") = true, py::arg("trail") = true,
      py::arg("grid") = true, py::arg("track") = "", py::arg("camera_distance") = py::none(),
      py::arg("azimuth") = py::none(), py::arg("elevation") = py::none(), py::arg("shadows") = false,
      py::arg("multisamples") = 4, py::arg("render_threads") = 1,
      "Films trial `trial` as `evodyn render` does. Returns a dict: 'frames' (keep evenly spaced frames, all "
      "when keep is None, as an array frames x height x width x 3 of uint8), 'times' (each kept frame's "
      "simulated time), 'frame_count', 'filmed_time', and, when `out` is a folder, the files written there "
      "as the CLI writes them ('video', 'filmstrip', 'png_frames')");
}

}  // namespace evodyn::python

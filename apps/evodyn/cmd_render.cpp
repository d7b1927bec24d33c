// evodyn render: film one trial of a saved genome off-screen (PNG frames, MP4, filmstrip).
#include <iostream>

#include "command.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/render/render_episode.hpp"

namespace evodyn::cli {
Command render_command() {
  return {"render", "Film a saved genome off-screen: PNG frames, an MP4 (with ffmpeg) and a filmstrip", [](CLI::App& app) {
  struct Options {
    GenomeOptions genome;
    std::string out;
    int trial = 0;
    std::uint64_t seed = 1;
    bool lesion = false, no_video = false, no_label = false, no_trail = false, no_grid = false;
    RenderSettings render;
    CameraSettings camera;
    FilmSettings film;
  };
  auto o = std::make_shared<Options>();
  o->genome.add_to(app);
  app.add_option("--out", o->out, "Output folder: frames/, video.mp4, filmstrip.png")->required();
  app.add_option("--trial", o->trial, "Which of the task's trials (starts) to play")->capture_default_str();
  app.add_option("--seed", o->seed, "Seed of the trial's random draws (neuron states, start)")->capture_default_str();
  app.add_flag("--lesion", o->lesion, "Remove the sensory input (sets task.sensors=off)");
  app.add_option("--width", o->render.width, "Frame width in pixels")->capture_default_str();
  app.add_option("--height", o->render.height, "Frame height in pixels")->capture_default_str();
  app.add_option("--fps", o->film.fps, "Video frames per second")->capture_default_str();
  app.add_option("--speed", o->film.speed, "Simulated time units per second of video")->capture_default_str();
  app.add_option("--duration", o->film.duration, "Simulated time to film (0: the whole trial)")->capture_default_str();
  app.add_option("--frames-every", o->film.frames_every, "Write every Nth video frame as a PNG (0: none)")
      ->capture_default_str();
  app.add_option("--filmstrip-frames", o->film.filmstrip_frames, "Evenly spaced frames in filmstrip.png (0: none)")
      ->capture_default_str();
  app.add_flag("--no-video", o->no_video, "Do not encode video.mp4");
  app.add_flag("--no-label", o->no_label, "Leave the time label out of the frames");
  app.add_flag("--no-trail", o->no_trail, "Do not draw the path the filmed body has travelled");
  app.add_flag("--no-grid", o->no_grid, "Do not draw grid lines on the floor");
  app.add_option("--track", o->camera.track,
                 "Body the camera follows, or 'world' for a fixed camera (default: the first body under the world, "
                 "or a fixed overhead view when the world draws an arena)");
  app.add_option("--camera-distance", o->camera.distance, "Camera distance (default: from the model's extent)");
  app.add_option("--azimuth", o->camera.azimuth, "Camera azimuth in degrees (default 90: +x to the right)");
  app.add_option("--elevation", o->camera.elevation,
                 "Camera elevation in degrees, negative looks down (default -55 following, -90 fixed)");
  app.add_flag("--shadows", o->render.shadows, "Render shadows (about 3x slower)");
  app.add_flag("--reflections", o->render.reflections, "Render reflections");
  app.add_flag("--skybox", o->render.skybox, "Render the model's skybox");
  app.add_option("--multisamples", o->render.multisamples, "Anti-aliasing samples per pixel (0: none, ~2.5x faster)")
      ->capture_default_str();
  app.add_option("--render-threads", o->render.render_threads,
                 "Mesa llvmpipe rasteriser threads (LP_NUM_THREADS; 0 renders on the calling thread). Keep 1 "
                 "beside a running `evodyn evolve`")
      ->capture_default_str();
  return CommandRun([o] {
    install_stop_handlers();  // its loops check for a stop request
    GenomeRecord genome = o->genome.load();
    if (o->lesion) switch_sensors_off(genome.config, "--lesion");
    o->film.video = !o->no_video;
    o->film.time_label = !o->no_label;
    o->film.trail = !o->no_trail;
    o->render.floor_grid = !o->no_grid;
    const auto model = load_task_model(genome.config, tasks());
    const FilmSummary s =
        render_episode(*model, genome.parameters, o->seed, o->trial, o->render, o->camera, o->film, o->out);
    std::cout << "filmed " << s.frames << " frames (" << s.filmed_time << " time units of trial " << o->trial
              << ") at " << o->render.width << "x" << o->render.height << "\n";
    if (s.png_frames > 0) std::cout << "  " << s.png_frames << " PNG frames in " << (o->out + "/frames") << "\n";
    if (s.video)
      std::cout << "  video     " << s.video->string() << " (" << s.video_encoder << ", " << o->film.fps << " fps)\n";
    else
      std::cout << "  no video: " << s.video_skipped << "\n";
    if (s.filmstrip) std::cout << "  filmstrip " << s.filmstrip->string() << "\n";
    return 0;
  });
}};
}

}  // namespace evodyn::cli

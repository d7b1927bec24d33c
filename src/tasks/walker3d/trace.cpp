#include "evodyn/tasks/walker3d/trace.hpp"

namespace evodyn {

Walk3dTrace trace_walk3d(const Walker3dModel& model, std::span<const double> params, Rng& rng, bool lesion,
                         double duration) {
  Walker3dEpisode episode(model);
  episode.configure(params);
  if (duration <= 0) duration = model.settings().duration;
  const WalkStart start = model.draw_start(rng);
  Walk3dTrace rec;
  rec.sensors = !lesion && model.settings().sensors != SensorCondition::Off;
  const Insect3dBody& body = episode.body();
  rec.gait.dt = body.dt();
  rec.gait.legs = model.layout().labels();
  rec.record = episode.run(start, rec.sensors, duration, [&] {
    const double x = body.distance();
    rec.gait.body_velocity.push_back(rec.gait.body_x.empty() ? 0.0 : (x - rec.gait.body_x.back()) / body.dt());
    rec.gait.time.push_back(body.time());
    rec.gait.body_x.push_back(x);
    std::vector<std::uint8_t> down(body.leg_count());
    std::vector<double> angle(body.leg_count());
    for (int i = 0; i < body.leg_count(); ++i) {
      down[i] = body.foot_down(i);
      angle[i] = body.leg_angle(i);
    }
    rec.gait.foot_down.push_back(std::move(down));
    rec.gait.leg_angle.push_back(std::move(angle));
    rec.gait.stable.push_back(!body.fallen());
    const Attitude a = body.attitude();
    rec.sideways.push_back(body.sideways());
    rec.height.push_back(body.height());
    rec.roll.push_back(a.roll);
    rec.pitch.push_back(a.pitch);
    rec.yaw.push_back(a.yaw);
  });
  return rec;
}

}  // namespace evodyn

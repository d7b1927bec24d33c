// Fig. 13 of the paper: black bars where a leg swings, white where it stands.
#include <algorithm>

#include "evodyn/analysis/gait.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/io/plot.hpp"

namespace evodyn {

void save_gait_diagram(const GaitTrace& trace, const std::filesystem::path& png, const std::string& title) {
  const std::size_t legs = trace.legs.size();
  const std::size_t samples = trace.time.size();
  if (legs == 0 || samples == 0) throw Error("gait diagram " + png.string() + ": the trace is empty");
  if (trace.foot_down.size() != samples) throw Error("gait diagram " + png.string() + ": foot_down and time differ in length");

  Figure figure;
  figure.title = title;
  figure.xlabel = "time";
  figure.width = 900;
  figure.height = 120 + 50 * static_cast<int>(legs);
  // Row 0 is at the bottom in plot coordinates; the first leg goes on top.
  for (std::size_t row = 0; row < legs; ++row) figure.ytic_labels.push_back(trace.legs[legs - 1 - row]);
  figure.yrange = {{-0.6, static_cast<double>(legs) - 0.4}};
  figure.xrange = {{trace.time.front(), trace.time.back() + trace.dt}};

  constexpr double half_height = 0.3;
  for (std::size_t leg = 0; leg < legs; ++leg) {
    const double row = static_cast<double>(legs - 1 - leg);
    // A swing bar covers its samples from the first foot-up sample to the end of the last.
    for (std::size_t i = 0; i < samples;) {
      if (trace.foot_down[i].at(leg)) {
        ++i;
        continue;
      }
      std::size_t last = i;
      while (last + 1 < samples && !trace.foot_down[last + 1].at(leg)) ++last;
      figure.boxes.push_back(Box{trace.time[i], row - half_height, trace.time[last] + trace.dt, row + half_height});
      i = last + 1;
    }
  }
  save_png(png, figure);
}

}  // namespace evodyn

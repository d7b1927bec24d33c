#pragma once
// Figures through gnuplot (pngcairo): a figure is a set of series and a few
// labels; the PNG is written to a temporary name and renamed, so a failed plot
// never leaves half a file. Without gnuplot the call throws Error saying so.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace evodyn {

struct Series {
  std::string title;                // legend entry ("" for none)
  std::vector<double> x, y;
  std::string style = "lines";      // gnuplot style: lines, points, linespoints, boxes...
  std::string color;                // "" = gnuplot's default cycle, else e.g. "#1f77b4"
  double width = 1.5;
};

// Axis-aligned rectangle (e.g. swing bars of a gait diagram) drawn filled.
struct Box {
  double x0, y0, x1, y1;
  std::string color = "black";
};

// A circle in plot coordinates (food patch, agent body).
struct Circle {
  double x, y, r;
  std::string color = "#2ca02c";
  bool filled = true;
};

struct Figure {
  std::string title, xlabel, ylabel;
  int width = 800, height = 600;
  bool log_y = false;
  bool equal_axes = false;          // one unit is the same length on both axes
  std::optional<std::pair<double, double>> xrange, yrange;
  std::vector<std::string> ytic_labels;  // when set, ytics 0..n-1 get these names
  std::vector<Series> series;
  std::vector<Box> boxes;
  std::vector<Circle> circles;
};

// Several figures stacked in one PNG (e.g. neuron traces, one panel per neuron).
void save_png(const std::filesystem::path& path, const std::vector<Figure>& panels, int width, int height);
void save_png(const std::filesystem::path& path, const Figure& figure);
bool gnuplot_available();

}  // namespace evodyn

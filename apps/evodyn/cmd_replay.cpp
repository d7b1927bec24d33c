// evodyn replay: play a saved genome back and write its traces and figures.
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/replay/replay.hpp"

namespace evodyn::cli {
namespace {

std::vector<double> parse_numbers(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw evodyn::Error("--start " + text + ": expected comma-separated numbers");
    }
  }
  return values;
}

}  // namespace

Command replay_command() {
  return {"replay", "Play a saved genome back: traces (CSV), summary.json and figures", [](CLI::App& app) {
  struct Options {
    GenomeOptions genome;
    std::string out;
    std::vector<std::string> starts;
    ReplayOptions replay;
  };
  auto o = std::make_shared<Options>();
  o->genome.add_to(app);
  app.add_option("--out", o->out, "Output folder")->required();
  app.add_option("--starts", o->replay.random_starts, "Use N random starts instead of the task's own");
  app.add_option("--seed", o->replay.seed, "Seed of random starts and neuron states");
  app.add_option("--start", o->starts, "An explicit start, e.g. X,Y,HEADING for chemotaxis (repeatable)");
  app.add_option("--duration", o->replay.duration, "Run length in time units (default: the task's)");
  app.add_flag("--lesion", o->replay.lesion_sensors, "Remove the sensory input");
  return CommandRun([o] {
    install_stop_handlers();  // its loops check for a stop request
    const GenomeRecord genome = o->genome.load();
    for (const auto& s : o->starts) o->replay.starts.push_back(parse_numbers(s));
    o->replay.out = o->out;
    create_output_folder(o->replay.out);
    o->replay.warn = [](const std::string& message) { std::cerr << "evodyn: warning: " << message << "\n"; };
    replay_genome(genome, o->replay);
    std::cout << "replay written to " << o->out << "\n";
    return 0;
  });
}};
}

}  // namespace evodyn::cli

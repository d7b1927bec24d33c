#include "evodyn/run/run_log.hpp"

#include "evodyn/base/json_integer.hpp"
#include "evodyn/base/number_format.hpp"

namespace evodyn {
namespace {

const char* half_name(char half) {
  switch (half) {
    case 'L': return "lower";
    case 'M': return "middle";
    case 'U': return "upper";
  }
  return "?";
}

std::string interval_text(const Interval& i) {
  std::string text = "[";
  text += format_shortest(i.lo);
  text += ", ";
  text += format_shortest(i.hi);
  text += ']';
  return text;
}

}  // namespace

std::string log_csv(const std::vector<LogRow>& rows) {
  std::string out =
      "generation,trials,evaluated,best,mean,std,best_ever,bias,converged,dpe_zooms,diverged,seconds\n";
  for (const LogRow& row : rows) {
    const GenerationStats& s = row.stats;
    out += std::to_string(s.generation) + "," + std::to_string(s.trials) + "," + std::to_string(s.evaluated) +
           "," + format_shortest(s.best) + "," + format_shortest(s.mean) + "," + format_shortest(s.std) + "," +
           format_shortest(s.best_ever) + "," + format_shortest(s.bias) + "," + std::to_string(s.converged) +
           "," + std::to_string(s.dpe_zooms) + "," + std::to_string(s.diverged) + "," +
           format_shortest(row.seconds) + "\n";
  }
  return out;
}

std::string dpe_log(const std::vector<DpeZoom>& zooms) {
  std::string out;
  for (const DpeZoom& z : zooms)
    out += "generation " + std::to_string(z.generation) + "\t" + z.name + "\t" + half_name(z.half) + " half\t" +
           interval_text(z.before) + " -> " + interval_text(z.after) + "\n";
  return out;
}

nlohmann::json to_json(const std::vector<LogRow>& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const LogRow& row : rows) {
    const GenerationStats& s = row.stats;
    j.push_back({s.generation, s.trials, s.evaluated, s.best, s.mean, s.std, s.best_ever, s.bias, s.converged,
                 s.dpe_zooms, s.diverged, row.seconds});
  }
  return j;
}

std::vector<LogRow> log_rows_from_json(const nlohmann::json& j) {
  std::vector<LogRow> rows;
  for (const auto& r : j) {
    LogRow row;
    GenerationStats& s = row.stats;
    s.generation = json_integer<std::int64_t>(r.at(0));
    s.trials = json_integer<std::int64_t>(r.at(1));
    s.evaluated = json_integer<std::int64_t>(r.at(2));
    s.best = r.at(3).get<double>();
    s.mean = r.at(4).get<double>();
    s.std = r.at(5).get<double>();
    s.best_ever = r.at(6).get<double>();
    s.bias = r.at(7).get<double>();
    s.converged = json_integer<std::int64_t>(r.at(8));
    s.dpe_zooms = json_integer<std::int64_t>(r.at(9));
    s.diverged = json_integer<std::int64_t>(r.at(10));
    row.seconds = r.at(11).get<double>();
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const std::vector<DpeZoom>& zooms) {
  nlohmann::json j = nlohmann::json::array();
  for (const DpeZoom& z : zooms)
    j.push_back({{"generation", z.generation}, {"parameter", z.parameter}, {"name", z.name},
                 {"half", std::string(1, z.half)}, {"before", {z.before.lo, z.before.hi}},
                 {"after", {z.after.lo, z.after.hi}}});
  return j;
}

std::vector<DpeZoom> zooms_from_json(const nlohmann::json& j) {
  std::vector<DpeZoom> zooms;
  for (const auto& z : j) {
    DpeZoom zoom;
    zoom.generation = json_integer<std::int64_t>(z.at("generation"));
    zoom.parameter = json_integer<std::size_t>(z.at("parameter"));
    zoom.name = z.at("name").get<std::string>();
    zoom.half = z.at("half").get<std::string>().at(0);
    zoom.before = {z.at("before").at(0).get<double>(), z.at("before").at(1).get<double>()};
    zoom.after = {z.at("after").at(0).get<double>(), z.at("after").at(1).get<double>()};
    zooms.push_back(zoom);
  }
  return zooms;
}

}  // namespace evodyn

// Save and restore of a GeneticAlgorithm: everything its future depends on, so a
// run continued from a checkpoint is bit-identical to one that never stopped.
// Doubles are stored as JSON numbers (nlohmann prints them round-trip exact);
// the RNG words as decimal strings, since JSON readers may not keep 64-bit integers.
#include <string>

#include "evodyn/base/error.hpp"
#include "evodyn/base/json_integer.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"

namespace evodyn {
namespace {

using nlohmann::json;

std::string bits_to_string(const Bits& bits) {
  std::string s(bits.size(), '0');
  for (std::size_t k = 0; k < bits.size(); ++k) s[k] = bits[k] ? '1' : '0';
  return s;
}

Bits bits_from_string(const std::string& s, std::size_t expected, const std::string& what) {
  if (s.size() != expected)
    throw Error("GA state: " + what + " has " + std::to_string(s.size()) + " bits, expected " +
                std::to_string(expected));
  Bits bits(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] != '0' && s[k] != '1') throw Error("GA state: " + what + " holds a character other than 0/1");
    bits[k] = s[k] == '1';
  }
  return bits;
}

json intervals_to_json(const std::vector<Interval>& intervals) {
  json j = json::array();
  for (const Interval& i : intervals) j.push_back({i.lo, i.hi});
  return j;
}

std::vector<Interval> intervals_from_json(const json& j, std::size_t expected, const std::string& what) {
  if (j.size() != expected)
    throw Error("GA state: " + what + " has " + std::to_string(j.size()) + " intervals, expected " +
                std::to_string(expected));
  std::vector<Interval> intervals;
  for (const json& i : j) intervals.push_back({i.at(0).get<double>(), i.at(1).get<double>()});
  return intervals;
}

json structures_to_json(const std::vector<SavedStructure>& structures) {
  json j = json::array();
  for (const SavedStructure& s : structures)
    j.push_back({{"bits", bits_to_string(s.bits)},
                 {"parameters", s.parameters},
                 {"intervals", intervals_to_json(s.intervals)},
                 {"fitness", s.error},
                 {"generation", s.generation}});
  return j;
}

std::vector<SavedStructure> structures_from_json(const json& j, const Encoding& encoding,
                                                 const std::string& what) {
  std::vector<SavedStructure> structures;
  for (const json& s : j) {
    SavedStructure entry;
    entry.bits = bits_from_string(s.at("bits").get<std::string>(), encoding.bit_count(), what);
    entry.parameters = s.at("parameters").get<std::vector<double>>();
    entry.intervals = intervals_from_json(s.at("intervals"), encoding.param_count(), what);
    entry.error = s.at("fitness").get<double>();
    entry.generation = json_integer<std::int64_t>(s.at("generation"));
    structures.push_back(std::move(entry));
  }
  return structures;
}

json stats_to_json(const GenerationStats& s) {
  return {{"generation", s.generation}, {"trials", s.trials}, {"evaluated", s.evaluated},
          {"best", s.best},             {"mean", s.mean},     {"std", s.std},
          {"best_ever", s.best_ever},   {"bias", s.bias},     {"converged", s.converged},
          {"dpe_zooms", s.dpe_zooms},   {"diverged", s.diverged}};
}

GenerationStats stats_from_json(const json& j) {
  GenerationStats s;
  s.generation = json_integer<std::int64_t>(j.at("generation"));
  s.trials = json_integer<std::int64_t>(j.at("trials"));
  s.evaluated = json_integer<std::int64_t>(j.at("evaluated"));
  s.best = j.at("best").get<double>();
  s.mean = j.at("mean").get<double>();
  s.std = j.at("std").get<double>();
  s.best_ever = j.at("best_ever").get<double>();
  s.bias = j.at("bias").get<double>();
  s.converged = json_integer<std::int64_t>(j.at("converged"));
  s.dpe_zooms = json_integer<std::int64_t>(j.at("dpe_zooms"));
  s.diverged = json_integer<std::int64_t>(j.at("diverged"));
  return s;
}

template <typename T>
std::vector<T> sized_vector(const json& j, std::size_t expected, const std::string& what) {
  auto v = j.get<std::vector<T>>();
  if (v.size() != expected)
    throw Error("GA state: " + what + " has " + std::to_string(v.size()) + " entries, expected " +
                std::to_string(expected));
  return v;
}

}  // namespace

nlohmann::json GeneticAlgorithm::save_state() const {
  json rng = json::array();
  for (std::uint64_t word : rng_.state()) rng.push_back(std::to_string(word));
  json population = json::array();
  for (const Bits& genome : population_) population.push_back(bits_to_string(genome));
  return {{"generation", generation_},
          {"trials", trials_},
          {"gens_without_eval", gens_without_eval_},
          {"dpe_zoom_count", dpe_zoom_count_},
          {"rng", rng},
          {"population", population},
          {"errors", errors_},
          {"evaluated", evaluated_},
          {"dpe_top_one", dpe_top_one_},
          {"dpe_top_zero", dpe_top_zero_},
          {"dpe_second_zero", dpe_second_zero_},
          {"intervals", intervals_to_json(encoding_.intervals())},
          {"saved", structures_to_json(saved_)},
          {"best", structures_to_json(best_)},
          {"stats", stats_to_json(stats_)}};
}

void GeneticAlgorithm::restore_state(const nlohmann::json& state) {
  try {
    const std::size_t n = population_.size();
    const std::size_t params = encoding_.param_count();
    const json& population = state.at("population");
    if (population.size() != n)
      throw Error("GA state: population has " + std::to_string(population.size()) +
                  " genomes, ga.population_size is " + std::to_string(n));
    std::vector<Bits> restored;
    for (std::size_t i = 0; i < n; ++i)
      restored.push_back(bits_from_string(population[i].get<std::string>(), encoding_.bit_count(),
                                          "population[" + std::to_string(i) + "]"));
    std::array<std::uint64_t, 4> words{};
    const json& rng = state.at("rng");
    if (rng.size() != words.size()) throw Error("GA state: rng must hold 4 words");
    for (std::size_t k = 0; k < words.size(); ++k) words[k] = std::stoull(rng[k].get<std::string>());

    auto errors = sized_vector<double>(state.at("errors"), n, "errors");
    auto evaluated = sized_vector<std::uint8_t>(state.at("evaluated"), n, "evaluated");
    auto top_one = sized_vector<double>(state.at("dpe_top_one"), params, "dpe_top_one");
    auto top_zero = sized_vector<double>(state.at("dpe_top_zero"), params, "dpe_top_zero");
    auto second_zero = sized_vector<double>(state.at("dpe_second_zero"), params, "dpe_second_zero");
    auto intervals = intervals_from_json(state.at("intervals"), params, "intervals");
    auto saved = structures_from_json(state.at("saved"), encoding_, "saved structure");
    auto best = structures_from_json(state.at("best"), encoding_, "best structure");
    const GenerationStats stats = stats_from_json(state.at("stats"));

    // Everything parsed: commit at once, so a bad state leaves the GA untouched.
    generation_ = json_integer<std::int64_t>(state.at("generation"));
    trials_ = json_integer<std::int64_t>(state.at("trials"));
    gens_without_eval_ = json_integer<std::int64_t>(state.at("gens_without_eval"));
    dpe_zoom_count_ = json_integer<std::int64_t>(state.at("dpe_zoom_count"));
    rng_.set_state(words);
    for (std::size_t i = 0; i < n; ++i) population_[i] = restored[i];
    errors_ = std::move(errors);
    evaluated_ = std::move(evaluated);
    dpe_top_one_ = std::move(top_one);
    dpe_top_zero_ = std::move(top_zero);
    dpe_second_zero_ = std::move(second_zero);
    encoding_.intervals() = std::move(intervals);
    saved_ = std::move(saved);
    best_ = std::move(best);
    stats_ = stats;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("GA state: ") + e.what());
  } catch (const std::logic_error& e) {  // std::stoull on a malformed word
    throw Error(std::string("GA state: bad rng word (") + e.what() + ")");
  }
}

}  // namespace evodyn

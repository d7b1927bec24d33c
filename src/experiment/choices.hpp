#pragma once
// The words of the string keys that pick an enumerator (ga.mode, ga.dpe_counts, ga.elite_slot,
// ga.stop_check, encoding.grid), written once: the schema takes its choices and default words
// from these tables, and reading a config maps the words back.
#include <string>
#include <utility>
#include <vector>

#include "evodyn/base/error.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn::choices {

template <typename E>
using Table = std::vector<std::pair<const char*, E>>;

inline const Table<SearchMode> kSearchModes = {{"standard", SearchMode::Standard},
                                               {"random", SearchMode::RandomSampling},
                                               {"selection", SearchMode::SelectionOnly},
                                               {"crossover", SearchMode::CrossoverOnly},
                                               {"mutation", SearchMode::MutationOnly}};
inline const Table<DpeCounting> kDpeCounts = {{"integer", DpeCounting::Integer}, {"real", DpeCounting::Real}};
inline const Table<EliteSlot> kEliteSlots = {{"last", EliteSlot::Last}, {"random", EliteSlot::Random}};
inline const Table<StopCheck> kStopChecks = {{"report", StopCheck::Report}, {"generation", StopCheck::Generation}};
inline const Table<Grid> kGrids = {{"gaucsd", Grid::GAucsd}, {"inclusive", Grid::Inclusive}};

template <typename E>
std::string word(const Table<E>& table, E value) {
  for (const auto& [name, e] : table)
    if (e == value) return name;
  throw Error("no word for an enumerator");  // every enumerator is in its table
}

template <typename E>
std::vector<std::string> words(const Table<E>& table) {
  std::vector<std::string> all;
  for (const auto& entry : table) all.emplace_back(entry.first);
  return all;
}

// The enumerator `key` names (the schema already limits it to the table's words).
template <typename E>
E value_of(const Table<E>& table, const Config& config, const std::string& key) {
  const std::string& text = config.get_string(key);
  for (const auto& [name, e] : table)
    if (text == name) return e;
  throw Error(config.source() + ": " + key + ": unknown value '" + text + "'");
}

}  // namespace evodyn::choices

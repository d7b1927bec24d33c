#include "evodyn/run/run_log.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <charconv>
#include <sstream>

#include "evodyn/run/checkpoint.hpp"
#include "evodyn/base/number_format.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

std::vector<LogRow> sample_rows() {
  std::vector<LogRow> rows;
  for (int g = 0; g < 3; ++g) {
    LogRow r;
    r.stats = {g, 50 * (g + 1), 50, 0.1 * (g + 1) / 3.0, 65146.25 / (g + 1), 1.0 / 7.0, 1e-300, 0.55 + g / 9.0,
               g, g / 2, g == 1 ? 3 : 0};
    r.seconds = 0.017 * g;
    rows.push_back(r);
  }
  return rows;
}

TEST(RunLog, CsvNumbersReadBackToTheSameDoubles) {
  const auto rows = sample_rows();
  std::istringstream csv(log_csv(rows));
  std::string line;
  std::getline(csv, line);
  for (const LogRow& row : rows) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<std::string> cells;
    std::stringstream cellstream(line);
    for (std::string cell; std::getline(cellstream, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 12u) << line;
    double best = 0, mean = 0, best_ever = 0;
    std::from_chars(cells[3].data(), cells[3].data() + cells[3].size(), best);
    std::from_chars(cells[4].data(), cells[4].data() + cells[4].size(), mean);
    std::from_chars(cells[6].data(), cells[6].data() + cells[6].size(), best_ever);
    EXPECT_EQ(best, row.stats.best);
    EXPECT_EQ(mean, row.stats.mean);
    EXPECT_EQ(best_ever, row.stats.best_ever);
    EXPECT_EQ(cells[10], std::to_string(row.stats.diverged));
  }
  EXPECT_EQ(format_shortest(0.1), "0.1");
}

TEST(RunLog, HistoryAndZoomsSurviveACheckpointRoundTrip) {
  const testing::ScratchFolder scratch;
  const auto path = scratch / "checkpoint.json";
  Checkpoint c;
  c.config = {{"task.name", "x"}};
  c.ga_state = {{"anything", 1}};
  c.history = sample_rows();
  c.zooms = {{4, 2, "w[inter->motor]", 'M', {-16, 16}, {-8, 8}}, {9, 0, "tau[sensor]", 'L', {0.5, 5}, {0.5, 2.75}}};
  c.seconds = 12.5;
  write_checkpoint(path, c);
  const Checkpoint back = read_checkpoint(path);
  EXPECT_EQ(log_csv(back.history), log_csv(c.history));
  EXPECT_EQ(dpe_log(back.zooms), dpe_log(c.zooms));
  EXPECT_EQ(back.seconds, 12.5);
  EXPECT_FALSE(back.finished);
  EXPECT_EQ(dpe_log(c.zooms),
            "generation 4\tw[inter->motor]\tmiddle half\t[-16, 16] -> [-8, 8]\n"
            "generation 9\ttau[sensor]\tlower half\t[0.5, 5] -> [0.5, 2.75]\n");
}

}  // namespace
}  // namespace evodyn

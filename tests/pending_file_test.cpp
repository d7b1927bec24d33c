// What a second Ctrl-C removes: the temporaries still being written, files and scratch folders
// alike, and nothing that its owner has already let go of.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "evodyn/base/pending_file.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& path) { std::ofstream(path) << "partial"; }

TEST(PendingFile, ASecondSignalRemovesPendingFilesAndEmptiesPendingFolders) {
  testing::ScratchFolder scratch;
  const fs::path file = scratch.path() / "best.json.tmp";
  const fs::path folder = scratch.path() / "evodyn-plot-abc";
  touch(file);
  fs::create_directory(folder);
  // More entries than one getdents64 buffer holds, with long names.
  for (int k = 0; k < 300; ++k) touch(folder / ("panel0_series" + std::to_string(k) + std::string(40, 'x') + ".dat"));
  const PendingFile pending_file(file);
  const PendingFile pending_folder(folder, PendingKind::folder);
  remove_pending_files();
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(folder));
  EXPECT_TRUE(fs::exists(scratch.path()));
}

TEST(PendingFile, WhatItsOwnerReleasedStays) {
  testing::ScratchFolder scratch;
  const fs::path file = scratch.path() / "log.csv";
  const fs::path folder = scratch.path() / "figures";
  touch(file);
  fs::create_directory(folder);
  touch(folder / "fitness.png");
  { const PendingFile released(file), released_folder(folder, PendingKind::folder); }
  remove_pending_files();
  EXPECT_TRUE(fs::exists(file));
  EXPECT_TRUE(fs::exists(folder / "fitness.png"));
}

}  // namespace
}  // namespace evodyn

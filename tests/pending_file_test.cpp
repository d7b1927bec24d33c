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

// A file and a folder holding `files` files, in the scratch folder.
struct Temporaries {
  fs::path file, folder;
};
Temporaries make_temporaries(const testing::ScratchFolder& scratch, int files) {
  Temporaries t{scratch.path() / "best.json.tmp", scratch.path() / "evodyn-plot-abc"};
  touch(t.file);
  fs::create_directory(t.folder);
  // Long names, and more of them than one getdents64 buffer holds when asked.
  for (int k = 0; k < files; ++k) touch(t.folder / ("panel0_series" + std::to_string(k) + std::string(40, 'x') + ".dat"));
  return t;
}

TEST(PendingFile, ASecondSignalRemovesPendingFilesAndEmptiesPendingFolders) {
  testing::ScratchFolder scratch;
  const Temporaries t = make_temporaries(scratch, 300);
  const PendingFile pending_file(t.file);
  const PendingFile pending_folder(t.folder, PendingKind::folder);
  remove_pending_files();
  EXPECT_FALSE(fs::exists(t.file));
  EXPECT_FALSE(fs::exists(t.folder));
  EXPECT_TRUE(fs::exists(scratch.path()));
}

TEST(PendingFile, WhatItsOwnerReleasedStays) {
  testing::ScratchFolder scratch;
  const Temporaries t = make_temporaries(scratch, 1);
  { const PendingFile released(t.file), released_folder(t.folder, PendingKind::folder); }
  remove_pending_files();
  EXPECT_TRUE(fs::exists(t.file));
  EXPECT_EQ(std::distance(fs::directory_iterator(t.folder), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace evodyn

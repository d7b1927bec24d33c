// The folder in "continue with: evodyn evolve --resume DIR" and ffmpeg's file names go through
// /bin/sh: what the shell reads back must be the text itself.
#include <gtest/gtest.h>

#include <cstdio>

#include "evodyn/base/shell_word.hpp"

namespace {

// What /bin/sh makes of `word`: printf's argument, echoed back.
std::string as_the_shell_reads(const std::string& word) {
  const std::string command = "printf %s " + word;
  std::FILE* shell = popen(command.c_str(), "r");
  std::string out;
  char chunk[256];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, shell)) > 0;) out.append(chunk, n);
  pclose(shell);
  return out;
}

TEST(ShellWord, PlainPathsStayAsTheyAre) {
  EXPECT_EQ(evodyn::shell_word("runs/chemotaxis-seed1"), "runs/chemotaxis-seed1");
  EXPECT_EQ(evodyn::shell_word("/tmp/a_b.c+d=e:f,g@h%i"), "/tmp/a_b.c+d=e:f,g@h%i");
}

TEST(ShellWord, EverythingElseReadsBackExactly) {
  for (const std::string text : {"my runs/seed 1", "it's", "$HOME", "a;b", "*", "", "back\\slash", "`x`"}) {
    EXPECT_NE(evodyn::shell_word(text), text.empty() ? "" : text) << text;
    EXPECT_EQ(as_the_shell_reads(evodyn::shell_word(text)), text) << evodyn::shell_word(text);
  }
}

}  // namespace

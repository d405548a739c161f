#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "common/diagnostics.hpp"

using namespace corvid;

TEST(Diagnostics, LocationFormats) {
  EXPECT_EQ((SourceLocation{"a.pddl", 3, 7}).str(), "a.pddl:3:7");
  EXPECT_EQ((SourceLocation{"a.pddl", 3, 0}).str(), "a.pddl:3");
  EXPECT_EQ((SourceLocation{"a.pddl", 0, 0}).str(), "a.pddl");
  InputError e({"d.pddl", 2, 5}, "expected ')'");
  EXPECT_STREQ(e.what(), "d.pddl:2:5: error: expected ')'");
  EXPECT_EQ(e.code(), ExitCode::kInputError);
}

TEST(Diagnostics, ReadMissingFileNamesIt) {
  try {
    readFile("/nonexistent/corvid.pddl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/corvid.pddl: error: cannot open file"),
              std::string::npos)
        << e.what();
  }
}

TEST(Diagnostics, AtomicWriteReplacesWholeFile) {
  std::string path = ::testing::TempDir() + "/corvid_atomic.txt";
  writeFileAtomic(path, "first");
  writeFileAtomic(path, "second");
  EXPECT_EQ(readFile(path), "second");
  EXPECT_THROW(writeFileAtomic("/nonexistent-dir/x.txt", "y"), std::runtime_error);
  std::remove(path.c_str());
}

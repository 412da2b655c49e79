// Issue 14: an output written through write_file_atomically is whole or absent; a failed
// write leaves no .partial file behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mission/outputs/mission_outputs.hpp"

namespace despin::mission {
namespace {

namespace fs = std::filesystem;

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("despin_outputs_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string error_of(const std::string& path) {
    try {
      write_file_atomically(path, "x,y\n1,2\n");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << "write succeeded";
    return "";
  }
  fs::path dir_;
};

TEST_F(OutputFiles, WritesTheWholeFileAndNoPartial) {
  const std::string p = (dir_ / "a.csv").string();
  write_file_atomically(p, "x,y\n1,2\n");
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "x,y\n1,2\n");
  EXPECT_FALSE(fs::exists(p + ".partial"));
}

TEST_F(OutputFiles, DirectoryInTheWayLeavesNoPartial) {
  const std::string p = (dir_ / "summary.json").string();
  fs::create_directories(p);
  EXPECT_EQ(error_of(p), "cannot write " + p + ": a directory is in the way");
  EXPECT_FALSE(fs::exists(p + ".partial"));
  EXPECT_TRUE(fs::is_directory(p));  // untouched
}

TEST_F(OutputFiles, UnopenablePathLeavesNothing) {
  // The parent of the path is a regular file: neither the .partial nor the file can exist.
  const std::string parent = (dir_ / "file").string();
  std::ofstream(parent) << "x";
  const std::string p = parent + "/out.csv";
  EXPECT_EQ(error_of(p), "cannot write " + p);
  EXPECT_FALSE(fs::exists(p + ".partial"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace despin::mission

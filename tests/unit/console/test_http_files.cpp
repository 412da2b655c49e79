#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "http_files.hpp"

namespace despin::console {
namespace {
namespace fs = std::filesystem;

class HttpFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/despin-http-files.XXXXXX";
    root_ = mkdtemp(tmpl);
    fs::create_directories(root_ / "page" / "sub");
    fs::create_directories(root_ / "page" / "node_modules" / "uplot" / "dist");
    std::ofstream(root_ / "page" / "index.html") << "<html>";
    std::ofstream(root_ / "page" / "sub" / "a b.js") << "1";
    std::ofstream(root_ / "page" / "node_modules" / "uplot" / "dist" / "uPlot.min.css") << "x";
    std::ofstream(root_ / "secret.txt") << "no";
    fs::create_symlink(root_ / "secret.txt", root_ / "page" / "escape.txt");
    mounts_ = {{"/", root_ / "page"}, {"/npm/", root_ / "page" / "node_modules"}};
  }
  void TearDown() override { fs::remove_all(root_); }
  std::optional<fs::path> get(const char* t) { return resolve_target(mounts_, t); }
  fs::path root_;
  std::vector<Mount> mounts_;
};

TEST_F(HttpFiles, ServesFilesOfTheMountedFolders) {
  EXPECT_EQ(get("/"), fs::canonical(root_ / "page" / "index.html"));
  EXPECT_EQ(get("/index.html?x=1#y"), fs::canonical(root_ / "page" / "index.html"));
  EXPECT_EQ(get("/sub/a%20b.js"), fs::canonical(root_ / "page" / "sub" / "a b.js"));
  EXPECT_EQ(get("/npm/uplot/dist/uPlot.min.css"),
            fs::canonical(root_ / "page" / "node_modules" / "uplot" / "dist" / "uPlot.min.css"));
  EXPECT_EQ(content_type("x.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(content_type("x.bin"), "application/octet-stream");
}

TEST_F(HttpFiles, RefusesPathsOutsideThePage) {
  for (const char* t : {"/../secret.txt", "/sub/../../secret.txt", "/%2e%2e/secret.txt", "/sub/%2E%2E/%2e%2e/secret.txt",
                        "/escape.txt", "/..%5csecret.txt", "/%00", "/%zz", "/%2", "relative.html", "", "/missing.html",
                        "/npm/../../secret.txt"})
    EXPECT_FALSE(get(t).has_value()) << t;
}

}  // namespace
}  // namespace despin::console

// Writes that fail say so, and a failed replacement keeps the old file whole.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/file_write.h"

namespace sky {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class FileWrite : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef __EMSCRIPTEN__
    GTEST_SKIP() << "the WebAssembly test runtime has no real file system";
#endif
    dir_ = fs::temp_directory_path() / ("skyscape-write-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(FileWrite, AFullDeviceIsAnError) {
  std::string error;
  EXPECT_FALSE(writeFile("/dev/full", "{\"frames\":1}\n", error));
  EXPECT_NE(error.find("/dev/full"), std::string::npos) << error;
  EXPECT_TRUE(writeFile((dir_ / "ok.json").string(), "{}", error)) << error;
  EXPECT_EQ(readAll(dir_ / "ok.json"), "{}");
  EXPECT_FALSE(writeFile((dir_ / "no-such-folder" / "x").string(), "{}", error));
}

TEST_F(FileWrite, AFailedReplacementKeepsTheOldFile) {
  const fs::path file = dir_ / "settings.ini";
  std::string error;
  ASSERT_TRUE(replaceFile(file.string(), "seed=7\n", error)) << error;
  // A disk that fills up: the process may write at most 4 kB per file.
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const bool ok = replaceFile(file.string(), std::string(100000, 'x'), error);
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_FALSE(ok);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(readAll(file), "seed=7\n");
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "settings.ini") << "left behind: " << entry.path();
  }
}

TEST_F(FileWrite, ReplacingThroughASymlinkKeepsTheLink) {
  const fs::path real = dir_ / "real.ini", link = dir_ / "link.ini";
  std::string error;
  ASSERT_TRUE(writeFile(real.string(), "old\n", error));
  fs::create_symlink("real.ini", link);
  ASSERT_TRUE(replaceFile(link.string(), "new\n", error)) << error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(readAll(real), "new\n");
}

}  // namespace
}  // namespace sky

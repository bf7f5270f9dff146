// Writes that fail say so, a failed replacement keeps the old file whole, and a replacement
// goes through symbolic links to a file, never over a FIFO or a device.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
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

TEST_F(FileWrite, ADanglingSymlinkGetsItsTargetCreated) {
  // settings.ini -> ../elsewhere/real.ini, read from the link's folder (not the current one).
  fs::create_directories(dir_ / "config");
  fs::create_directories(dir_ / "elsewhere");
  const fs::path link = dir_ / "config" / "settings.ini", real = dir_ / "elsewhere" / "real.ini";
  fs::create_symlink(fs::path("..") / "elsewhere" / "real.ini", link);
  std::string error;
  ASSERT_TRUE(replaceFile(link.string(), "seed=7\n", error)) << error;
  EXPECT_TRUE(fs::is_symlink(link)) << "the link was replaced by a file";
  EXPECT_EQ(readAll(real), "seed=7\n");
  // A chain of links ends at the same file.
  fs::create_symlink(link, dir_ / "chain.ini");
  ASSERT_TRUE(replaceFile((dir_ / "chain.ini").string(), "seed=8\n", error)) << error;
  EXPECT_TRUE(fs::is_symlink(dir_ / "chain.ini"));
  EXPECT_EQ(readAll(real), "seed=8\n");
}

TEST_F(FileWrite, SymlinksThatLoopAreRefusedAndKept) {
  const fs::path a = dir_ / "a.ini", b = dir_ / "b.ini";
  fs::create_symlink("b.ini", a);
  fs::create_symlink("a.ini", b);
  std::string error;
  EXPECT_FALSE(replaceFile(a.string(), "seed=7\n", error));
  EXPECT_NE(error.find(a.string()), std::string::npos) << error;
  EXPECT_NE(error.find("loop"), std::string::npos) << error;
  EXPECT_TRUE(fs::is_symlink(a) && fs::is_symlink(b)) << "a link was replaced by a file";
}

#ifndef __EMSCRIPTEN__  // mkfifo: a FIFO stands in for a device (/dev/null), which a test must not risk

bool isFifo(const fs::path& p) {
  struct stat s {};
  return ::lstat(p.c_str(), &s) == 0 && S_ISFIFO(s.st_mode);
}

TEST_F(FileWrite, AFifoIsLeftAsItIsThroughALinkOrNot) {
  const fs::path fifo = dir_ / "pipe", link = dir_ / "settings.ini";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0) << std::strerror(errno);
  fs::create_symlink("pipe", link);
  for (const fs::path& p : {fifo, link}) {
    std::string error;
    EXPECT_FALSE(replaceFile(p.string(), "seed=7\n", error)) << p;
    EXPECT_NE(error.find(p.string()), std::string::npos) << error;
    EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
    EXPECT_TRUE(isFifo(fifo)) << "the FIFO was replaced by a file, saving through " << p;
    EXPECT_TRUE(fs::is_symlink(link));
  }
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_TRUE(entry.path() == fifo || entry.path() == link) << "left behind: " << entry.path();
  }
}

#endif

}  // namespace
}  // namespace sky

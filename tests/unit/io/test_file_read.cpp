// Reading a named file opens only a regular one: a FIFO never blocks, a device is never read
// without end, and a file over the limit is refused, each with its path in the error.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>

#include "core/io/file_read.h"

namespace sky {
namespace {

namespace fs = std::filesystem;

class FileRead : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef __EMSCRIPTEN__
    GTEST_SKIP() << "the WebAssembly test runtime has no real file system";
#endif
    dir_ = fs::temp_directory_path() / ("skyscape-read-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  fs::path dir_;
};

TEST_F(FileRead, ARegularFileIsReadThroughASymlink) {
  write(dir_ / "script.txt", "0.5 press W\n");
  fs::create_symlink("script.txt", dir_ / "link.txt");
  std::string text, error;
  ASSERT_TRUE(readFile((dir_ / "link.txt").string(), "script file", 1024, text, error)) << error;
  EXPECT_EQ(text, "0.5 press W\n");
}

TEST_F(FileRead, AMissingFileOrAFolderIsAnErrorNamingIt) {
  std::string text, error;
  const std::string missing = (dir_ / "missing.txt").string();
  EXPECT_FALSE(readFile(missing, "script file", 1024, text, error));
  EXPECT_NE(error.find("cannot read script file '" + missing + "'"), std::string::npos) << error;
  EXPECT_FALSE(readFile(dir_.string(), "script file", 1024, text, error));
  EXPECT_NE(error.find("folder"), std::string::npos) << error;
  EXPECT_NE(error.find(dir_.string()), std::string::npos) << error;
}

TEST_F(FileRead, AFileOverTheLimitIsRefused) {
  write(dir_ / "big.ini", std::string(17, 'x'));
  write(dir_ / "just.ini", std::string(16, 'x'));
  std::string text = "unchanged", error;
  EXPECT_FALSE(readFile((dir_ / "big.ini").string(), "settings file", 16, text, error));
  EXPECT_NE(error.find("larger than 16 bytes"), std::string::npos) << error;
  EXPECT_EQ(text, "unchanged");
  EXPECT_TRUE(readFile((dir_ / "just.ini").string(), "settings file", 16, text, error)) << error;
  EXPECT_EQ(text.size(), 16u);
}

#ifndef __EMSCRIPTEN__  // a device and a FIFO (mkfifo) of the machine's own file system

TEST_F(FileRead, ADeviceIsRefusedNotReadWithoutEnd) {
  fs::create_symlink("/dev/zero", dir_ / "settings.ini");  // what a hostile settings file can be
  std::string text, error;
  for (const fs::path& p : {fs::path("/dev/zero"), dir_ / "settings.ini"}) {
    EXPECT_FALSE(readFile(p.string(), "settings file", std::size_t{1} << 20, text, error));
    EXPECT_NE(error.find(p.string()), std::string::npos) << error;
    EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  }
  EXPECT_TRUE(text.empty());
}

TEST_F(FileRead, AFifoIsRefusedWithoutWaitingForAWriter) {
  const fs::path fifo = dir_ / "pipe", link = dir_ / "settings.ini";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0) << std::strerror(errno);
  fs::create_symlink("pipe", link);
  for (const fs::path& p : {fifo, link}) {
    auto reading = std::async(std::launch::async, [&] {
      std::string text, error;
      return std::make_pair(readFile(p.string(), "settings file", 1024, text, error), error);
    });
    if (reading.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
      ADD_FAILURE() << "reading " << p << " waits for a writer";
      ::close(::open(fifo.c_str(), O_WRONLY | O_NONBLOCK));  // a writer that leaves at once: the read ends
    }
    const auto [ok, error] = reading.get();
    EXPECT_FALSE(ok);
    EXPECT_NE(error.find(p.string()), std::string::npos) << error;
    EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  }
}

#endif

}  // namespace
}  // namespace sky

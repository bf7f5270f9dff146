#include "core/io/file_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace sky {

namespace {

std::string why(const std::string& path, const char* step) {
  return "cannot write '" + path + "' (" + step + "): " + std::strerror(errno);
}

bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// Open, write, sync (when `sync`), close: the first failing step is the error.
bool writeTo(const std::string& path, int flags, std::string_view bytes, bool sync, std::string& error,
             mode_t mode = 0644) {
  const int fd = ::open(path.c_str(), flags | O_WRONLY | O_CLOEXEC, mode);
  if (fd < 0) return error = why(path, "open"), false;
  bool ok = writeAll(fd, bytes);
  if (!ok) error = why(path, "write");
  if (ok && sync && ::fsync(fd) != 0 && errno != EINVAL) ok = false, error = why(path, "sync");  // EINVAL: a device
  if (::close(fd) != 0 && ok) ok = false, error = why(path, "close");
  return ok;
}

}  // namespace

bool writeFile(const std::string& path, std::string_view bytes, std::string& error) {
  return writeTo(path, O_CREAT | O_TRUNC, bytes, false, error);
}

bool replaceFile(const std::string& path, std::string_view bytes, std::string& error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(target, ec)) {  // write through the links, to the file they end at
    const fs::path real = fs::weakly_canonical(target, ec);
    if (!ec) target = real;
  }
  struct stat old {};
  const mode_t mode = ::stat(target.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644;  // keep 0600 a 0600
  // One temporary name per process and save: two instances never share one.
  static std::atomic<unsigned> counter{0};
  const std::string partial = target.string() + ".partial-" + std::to_string(::getpid()) + "-" +
                              std::to_string(counter.fetch_add(1));
  if (!writeTo(partial, O_CREAT | O_EXCL, bytes, true, error, mode)) {
    ::unlink(partial.c_str());
    return false;
  }
  if (std::rename(partial.c_str(), target.string().c_str()) != 0) {
    error = why(target.string(), "rename");
    ::unlink(partial.c_str());
    return false;
  }
  return true;
}

}  // namespace sky

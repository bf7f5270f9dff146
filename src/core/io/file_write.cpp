#include "core/io/file_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/io/quote.h"

namespace sky {

namespace {

std::string why(const std::string& path, const char* step) {
  return "cannot write " + quote(path, kQuotedPath) + " (" + step + "): " + std::strerror(errno);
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

// Where `path`'s chain of symbolic links ends (`path` itself when it is none): a name that may
// not exist yet (a dangling link's target, created by the save). False for a loop.
bool linkTarget(const std::string& path, std::string& target, std::string& error) {
  namespace fs = std::filesystem;
  constexpr int kMaxLinks = 40;  // Linux's own limit: more is a loop
  fs::path at = path;
  for (int links = 0; links <= kMaxLinks; ++links) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(at, ec))) return target = at.string(), true;
    const fs::path next = fs::read_symlink(at, ec);
    if (ec) return error = "cannot write " + quote(path, kQuotedPath) + " (readlink): " + ec.message(), false;
    at = at.parent_path() / next;  // a relative link is read from its own folder ("/" keeps an absolute one)
  }
  error = "cannot write " + quote(path, kQuotedPath) + ": its symbolic links form a loop";
  return false;
}

}  // namespace

bool writeFile(const std::string& path, std::string_view bytes, std::string& error) {
  return writeTo(path, O_CREAT | O_TRUNC, bytes, false, error);
}

bool replaceFile(const std::string& path, std::string_view bytes, std::string& error) {
  std::string target;
  if (!linkTarget(path, target, error)) return false;
  struct stat old {};
  if (::lstat(target.c_str(), &old) != 0 && errno != ENOENT) return error = why(target, "stat"), false;
  // Only a file is replaced: a rename over a FIFO or a device (/dev/null) would turn it into one.
  if (old.st_mode != 0 && !S_ISREG(old.st_mode)) {
    const std::string what = target == path ? "it" : "its link's target '" + target + "'";
    error = "cannot write " + quote(path, kQuotedPath) + ": " + what + " is not a regular file, so it is left as it is";
    return false;
  }
  const mode_t mode = old.st_mode != 0 ? (old.st_mode & 07777) : 0644;  // keep 0600 a 0600
  // One temporary name per process and save: two instances never share one.
  static std::atomic<unsigned> counter{0};
  const std::string partial = target + ".partial-" + std::to_string(::getpid()) + "-" +
                              std::to_string(counter.fetch_add(1));
  if (!writeTo(partial, O_CREAT | O_EXCL, bytes, true, error, mode)) {
    ::unlink(partial.c_str());
    return false;
  }
  if (std::rename(partial.c_str(), target.c_str()) != 0) {
    error = why(target, "rename");
    ::unlink(partial.c_str());
    return false;
  }
  return true;
}

}  // namespace sky

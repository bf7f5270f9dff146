#include "core/io/file_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/io/quote.h"

namespace sky {

namespace {

// "larger than 16 MiB", or in bytes where the limit is not a whole number of MiB.
std::string sizeLimit(std::size_t maxBytes) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  if (maxBytes >= kMiB && maxBytes % kMiB == 0) return "larger than " + std::to_string(maxBytes / kMiB) + " MiB";
  return "larger than " + std::to_string(maxBytes) + " bytes";
}

// Why what stat() or fstat() found cannot be read as a file; empty when it can.
std::string notAFile(const struct stat& s, std::size_t maxBytes) {
  if (S_ISDIR(s.st_mode)) return "it is a folder, not a file";
  if (!S_ISREG(s.st_mode)) return "not a regular file (a FIFO, a device or a socket)";
  if (static_cast<unsigned long long>(s.st_size) > maxBytes) return sizeLimit(maxBytes);
  return {};
}

}  // namespace

bool readFile(const std::string& path, const std::string& what, std::size_t maxBytes, std::string& text,
              std::string& error) {
  const std::string cannot = "cannot read " + what + " " + quote(path, kQuotedPath) + ": ";
  struct stat s {};
  // Checked before opening: opening a FIFO for reading waits for a writer.
  if (::stat(path.c_str(), &s) != 0) return error = cannot + std::strerror(errno), false;
  if (std::string why = notAFile(s, maxBytes); !why.empty()) return error = cannot + why, false;
  // O_NONBLOCK and fstat: a FIFO swapped in since the check neither blocks nor gets read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return error = cannot + std::strerror(errno), false;
  std::string why = ::fstat(fd, &s) != 0 ? std::strerror(errno) : notAFile(s, maxBytes);
  std::string bytes;
  char chunk[65536];
  while (why.empty()) {  // at most maxBytes + 1: a file that grows past the limit stops there
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) why = std::strerror(errno);
    if (n <= 0) break;
    bytes.append(chunk, static_cast<std::size_t>(n));
    if (bytes.size() > maxBytes) why = sizeLimit(maxBytes);
  }
  ::close(fd);
  if (!why.empty()) return error = cannot + why, false;
  text = std::move(bytes);
  return true;
}

}  // namespace sky

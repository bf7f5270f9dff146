// Writing files so that a failure is never reported as success: every step (open, write,
// flush, sync, close, rename) is checked, and the error says which file and why. POSIX
// (Linux, macOS, and Emscripten's file system).
#pragma once

#include <string>
#include <string_view>

namespace sky {

// Writes `bytes` to `path` (a device such as /dev/null works too). False, with `error` set,
// when any step failed.
bool writeFile(const std::string& path, std::string_view bytes, std::string& error);

// Replaces `path` with `bytes` all at once: written to a temporary file of its own beside
// the target, synced, then renamed over it, so a failure (a full disk) keeps the old file
// whole. Symbolic links are written through: the file they end at is replaced (keeping its
// permissions), or created where a link dangles (read from the link's folder), and the links
// stay. Refused, with nothing written: a target that is not a regular file (a FIFO, a device
// such as /dev/null, a folder), and links that form a loop.
bool replaceFile(const std::string& path, std::string_view bytes, std::string& error);

}  // namespace sky

// Reading a whole file that the person named (a script, the settings) without trusting what
// the name leads to: only a regular file is opened, so a FIFO never blocks and a device such as
// /dev/zero is never read without end, and a file over the size limit is refused. POSIX (Linux,
// macOS, and Emscripten's file system).
#pragma once

#include <cstddef>
#include <string>

namespace sky {

// Reads the regular file at `path` (symbolic links followed) into `text`. False, with `error`
// saying "cannot read WHAT 'PATH': why", when it is missing or unreadable, not a regular file
// (a folder, a FIFO, a device, a socket) or larger than `maxBytes`.
bool readFile(const std::string& path, const std::string& what, std::size_t maxBytes, std::string& text,
              std::string& error);

}  // namespace sky

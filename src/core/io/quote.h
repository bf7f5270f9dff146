// Text that came from outside (a flag's value, a script's word, a path) as a message quotes it:
// cut to `most` bytes with the size said, and every byte that is not printable ASCII (and the
// backslash) written as \xNN, so a 1 MB token, a NUL or a terminal's escape sequence never
// reaches the person raw.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sky {

inline constexpr std::size_t kQuotedWord = 60;    // a value or a word
inline constexpr std::size_t kQuotedPath = 4096;  // a path (no system opens a longer one)

// 'text', or 'its first `most` bytes...' (N bytes).
std::string quote(std::string_view text, std::size_t most = kQuotedWord);

}  // namespace sky

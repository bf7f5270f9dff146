// Numbers as people write them in flags, settings files and scripts: read and written in the
// "C" locale's form (a point for the decimals, as this program never changes its locale), with
// no iostreams (which would add about 80 kB to the page).
#pragma once

#include <string>
#include <string_view>

namespace sky {

// The whole of `text` as a finite decimal number ("0.5", "-3", "1e3"); false for anything else
// (an empty text, trailing characters, hexadecimal, inf, nan, or out of a double's range).
bool parseNumber(std::string_view text, double& out);

// The shortest text (6 to 17 significant digits) that parseNumber reads back as `value`.
std::string shortestNumberText(double value);

}  // namespace sky

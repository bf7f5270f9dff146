#include "core/io/number_text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sky {

bool parseNumber(std::string_view text, double& out) {
  if (text.empty() || text.find_first_of("xX \t\r\n\f\v") != std::string_view::npos) return false;
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::string shortestNumberText(double value) {
  char buf[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    double back = 0.0;
    if (parseNumber(buf, back) && back == value) break;
  }
  return buf;
}

}  // namespace sky

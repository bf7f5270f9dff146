#include "core/report/landing_records.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/io/number_text.h"

namespace sky {
namespace {

// The next space-separated word of `line` from `at`, moving `at` past it and the space.
std::string_view word(std::string_view line, std::size_t& at) {
  const std::size_t end = std::min(line.find(' ', at), line.size());
  const std::string_view w = line.substr(at, end - at);
  at = std::min(end + 1, line.size());
  return w;
}

}  // namespace

LandingRecords LandingRecords::parse(const std::string& text) {
  LandingRecords out;
  std::size_t start = 0;
  while (start < text.size() && out.records_.size() < kMaxLandingRecords) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t at = 0;
    double seed = 0.0, sink = 0.0;
    const bool numbers = parseNumber(word(line, at), seed) && parseNumber(word(line, at), sink);
    const std::string_view runway = line.substr(at);
    const bool whole = seed >= 0.0 && seed <= 4294967295.0 && seed == std::floor(seed);
    if (!numbers || !whole || sink < 0.0 || runway.empty() || runway.find('\0') != std::string_view::npos) continue;
    const auto s = static_cast<std::uint32_t>(seed);
    if (out.best(s, std::string(runway)) >= 0.0) continue;  // a runway's first line is its record
    out.records_.push_back({s, sink, std::string(runway)});
  }
  return out;
}

std::string LandingRecords::text() const {
  std::string out;
  for (const LandingRecord& r : records_) {
    out += std::to_string(r.seed) + " " + shortestNumberText(r.sinkRate) + " " + r.runway + "\n";
  }
  return out;
}

bool LandingRecords::add(std::uint32_t seed, const std::string& runway, double sinkRate) {
  const auto same = [&](const LandingRecord& r) { return r.seed == seed && r.runway == runway; };
  const auto old = std::find_if(records_.begin(), records_.end(), same);
  if (old != records_.end()) {
    if (old->sinkRate <= sinkRate) return false;
    records_.erase(old);
  }
  records_.insert(records_.begin(), {seed, sinkRate, runway});
  if (records_.size() > kMaxLandingRecords) records_.pop_back();
  return true;
}

double LandingRecords::best(std::uint32_t seed, const std::string& runway) const {
  for (const LandingRecord& r : records_) {
    if (r.seed == seed && r.runway == runway) return r.sinkRate;
  }
  return -1.0;
}

}  // namespace sky

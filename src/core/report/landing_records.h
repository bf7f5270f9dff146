// The softest landing on each runway, kept between runs (the settings' folder, or the browser's
// storage): one line a runway, "SEED SINK-RATE NAME" ("1 0.84 Lindunis 18/36"), the worlds told
// apart by their seed. Lines that do not read so are dropped; at most kMaxLandingRecords are
// kept, the most recently bettered first.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sky {

inline constexpr std::size_t kMaxLandingRecords = 200;

struct LandingRecord {
  std::uint32_t seed = 0;
  double sinkRate = 0.0;  // m/s at the touchdown
  std::string runway;     // "Lindunis 18/36"
};

class LandingRecords {
 public:
  static LandingRecords parse(const std::string& text);
  std::string text() const;

  // A landing: true when it is the runway's softest (it is kept, first in the list).
  bool add(std::uint32_t seed, const std::string& runway, double sinkRate);
  // The runway's softest landing (m/s), or < 0 for none.
  double best(std::uint32_t seed, const std::string& runway) const;
  const std::vector<LandingRecord>& records() const { return records_; }

 private:
  std::vector<LandingRecord> records_;
};

}  // namespace sky

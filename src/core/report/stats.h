// Frame statistics for the HUD, the --stats file and the page's Module.skyscapeStats().
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sky {

class FrameTimer {
 public:
  void record(double seconds);
  long long frames() const { return frames_; }
  double meanMs() const { return frames_ ? 1000.0 * total_ / frames_ : 0.0; }
  double worstMs() const { return 1000.0 * worst_; }
  double lastMs() const { return 1000.0 * last_; }
  // Over the most recent frames that make up about a second (at least one, at most kHistory):
  // the mean frame rate and the worst frame time, steadier to read than one frame's.
  struct Recent {
    double fps = 0.0, worstMs = 0.0;
  };
  Recent recent() const;
  // The last kHistory frame times in milliseconds, oldest first (for the HUD's graph).
  static constexpr std::size_t kHistory = 120;
  std::array<float, kHistory> historyMs() const;

 private:
  long long frames_ = 0;
  double total_ = 0.0, worst_ = 0.0, last_ = 0.0;
  std::array<float, kHistory> ring_{};
  std::size_t head_ = 0;
};

// A JSON object built field by field (numbers, strings, booleans, arrays of numbers, objects).
class JsonObject {
 public:
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, long long value);
  JsonObject& add(const std::string& key, int value) { return add(key, static_cast<long long>(value)); }
  JsonObject& add(const std::string& key, std::size_t value) { return add(key, static_cast<long long>(value)); }
  JsonObject& add(const std::string& key, bool value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonObject& addArray(const std::string& key, const std::vector<double>& values);
  JsonObject& addObject(const std::string& key, const JsonObject& value);
  std::string str() const;

 private:
  std::vector<std::pair<std::string, std::string>> fields_;  // key, JSON text
};

std::string jsonQuote(const std::string& s);

}  // namespace sky

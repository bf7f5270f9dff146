#include "core/report/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sky {

void FrameTimer::record(double seconds) {
  ++frames_;
  total_ += seconds;
  worst_ = std::max(worst_, seconds);
  last_ = seconds;
  ring_[head_] = static_cast<float>(seconds * 1000.0);
  head_ = (head_ + 1) % kHistory;
}

FrameTimer::Recent FrameTimer::recent() const {
  Recent r;
  double seconds = 0.0;
  int counted = 0;
  const int available = static_cast<int>(std::min<long long>(frames_, static_cast<long long>(kHistory)));
  for (int i = 1; i <= available && seconds < 1.0; ++i) {
    const double ms = ring_[(head_ + kHistory - static_cast<std::size_t>(i)) % kHistory];
    seconds += ms / 1000.0;
    r.worstMs = std::max(r.worstMs, ms);
    ++counted;
  }
  r.fps = seconds > 0.0 ? counted / seconds : 0.0;
  return r;
}

std::array<float, FrameTimer::kHistory> FrameTimer::historyMs() const {
  std::array<float, kHistory> out{};
  for (std::size_t i = 0; i < kHistory; ++i) out[i] = ring_[(head_ + i) % kHistory];
  return out;
}

std::string jsonQuote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

JsonObject& JsonObject::add(const std::string& key, double value) {
  fields_.emplace_back(key, number(value));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, long long value) {
  fields_.emplace_back(key, std::to_string(value));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, bool value) {
  fields_.emplace_back(key, value ? "true" : "false");
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, const std::string& value) {
  fields_.emplace_back(key, jsonQuote(value));
  return *this;
}

JsonObject& JsonObject::addObject(const std::string& key, const JsonObject& value) {
  fields_.emplace_back(key, value.str());
  return *this;
}

JsonObject& JsonObject::addArray(const std::string& key, const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? "," : "") + number(values[i]);
  fields_.emplace_back(key, text + "]");
  return *this;
}

std::string JsonObject::str() const {
  std::string out = "{";
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    out += (i ? "," : "") + jsonQuote(fields_[i].first) + ":" + fields_[i].second;
  }
  return out + "}";
}

}  // namespace sky

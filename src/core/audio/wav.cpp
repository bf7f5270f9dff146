#include "core/audio/wav.h"

#include <algorithm>
#include <cmath>

namespace sky {

std::int16_t pcm16(float sample) {
  const float scaled = std::clamp(sample, -1.0f, 1.0f) * 32767.0f;
  return static_cast<std::int16_t>(std::lround(scaled));
}

std::string wavFile(const std::vector<std::int16_t>& samples, int channels, int sampleRate) {
  std::string out;
  const auto u32 = [&out](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  const auto u16 = [&out](std::uint16_t v) {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>(v >> 8));
  };
  const std::uint32_t dataBytes = static_cast<std::uint32_t>(samples.size() * 2);
  out.reserve(44 + dataBytes);
  out += "RIFF";
  u32(36 + dataBytes);
  out += "WAVEfmt ";
  u32(16);  // the format chunk's size
  u16(1);   // PCM
  u16(static_cast<std::uint16_t>(channels));
  u32(static_cast<std::uint32_t>(sampleRate));
  u32(static_cast<std::uint32_t>(sampleRate * channels * 2));  // bytes a second
  u16(static_cast<std::uint16_t>(channels * 2));                // bytes a frame
  u16(16);                                                       // bits a sample
  out += "data";
  u32(dataBytes);
  for (const std::int16_t s : samples) u16(static_cast<std::uint16_t>(s));
  return out;
}

}  // namespace sky

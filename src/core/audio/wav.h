// The WAV file of a flight's sound (--audio-out): 16-bit PCM, little-endian, as every audio
// tool reads it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sky {

// A sample in [-1, 1] as 16-bit PCM (rounded to the nearest step; beyond the range, clamped).
std::int16_t pcm16(float sample);

// The whole file: the RIFF header and `samples` (interleaved by channel).
std::string wavFile(const std::vector<std::int16_t>& samples, int channels, int sampleRate);

}  // namespace sky

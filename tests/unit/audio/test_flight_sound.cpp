// The flight's sound, heard through its samples: loudness (RMS), pitch (the strongest
// frequency, by a Goertzel scan) and smoothness (the largest step between two samples).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/audio/flight_sound.h"
#include "core/audio/wav.h"

namespace sky {
namespace {

constexpr int kRate = sound::kSampleRate;

std::vector<float> play(FlightSound& s, const SoundInput& in, double seconds) {
  s.set(in);
  std::vector<float> out(static_cast<std::size_t>(seconds * kRate) * 2);
  s.render(out.data(), static_cast<int>(out.size() / 2));
  return out;
}

// The channels' mean, from `from` seconds to the end.
std::vector<double> mono(const std::vector<float>& stereo, double from = 0.0) {
  std::vector<double> m;
  for (std::size_t i = static_cast<std::size_t>(from * kRate) * 2; i + 1 < stereo.size(); i += 2) {
    m.push_back(0.5 * (stereo[i] + stereo[i + 1]));
  }
  return m;
}

double rms(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double decibels(double ratio) { return 20.0 * std::log10(ratio); }

// The power at `hz` (Goertzel), per sample.
double powerAt(const std::vector<double>& x, double hz) {
  const double w = 2.0 * std::cos(2.0 * 3.14159265358979 * hz / kRate);
  double s1 = 0.0, s2 = 0.0;
  for (const double v : x) {
    const double s0 = v + w * s1 - s2;
    s2 = s1;
    s1 = s0;
  }
  return (s1 * s1 + s2 * s2 - w * s1 * s2) / static_cast<double>(x.size());
}

double strongestHz(const std::vector<double>& x, double lo, double hi, double step) {
  double best = lo, bestPower = -1.0;
  for (double f = lo; f <= hi; f += step) {
    const double p = powerAt(x, f);
    if (p > bestPower) bestPower = p, best = f;
  }
  return best;
}

double largestStep(const std::vector<double>& x) {
  double step = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) step = std::max(step, std::fabs(x[i] - x[i - 1]));
  return step;
}

SoundInput cruise(double throttle, double airspeed = 40.0) {
  SoundInput in;
  in.throttle = throttle;
  in.airspeed = airspeed;
  return in;
}

TEST(FlightSound, FullThrottleIsLouderAndHigherThanIdle) {
  FlightSound s;
  const std::vector<double> idle = mono(play(s, cruise(0.0), 4.0));
  const std::vector<double> full = mono(play(s, cruise(1.0), 4.0));
  EXPECT_GE(decibels(rms(full) / rms(idle)), 3.0);
  // The last second of each: the engine has spooled to the note its state gives.
  const std::vector<double> idleEnd(idle.end() - kRate, idle.end()), fullEnd(full.end() - kRate, full.end());
  const double low = strongestHz(idleEnd, 30.0, 200.0, 0.5), high = strongestHz(fullEnd, 30.0, 200.0, 0.5);
  EXPECT_NEAR(low, sound::engineHz(0.0, false, 40.0), 2.0);
  EXPECT_NEAR(high, sound::engineHz(1.0, false, 40.0), 2.0);
  EXPECT_GT(high, low * 1.5);
}

TEST(FlightSound, BoostIsLouderAndFuller) {
  FlightSound plain, boosted;
  SoundInput on = cruise(1.0, 0.0);
  on.boost = true;
  const std::vector<double> a = mono(play(plain, cruise(1.0, 0.0), 3.0), 2.0);
  const std::vector<double> b = mono(play(boosted, on, 3.0), 2.0);
  EXPECT_GE(decibels(rms(b) / rms(a)), 1.0);
  EXPECT_GT(strongestHz(b, 30.0, 200.0, 0.5), strongestHz(a, 30.0, 200.0, 0.5));
}

TEST(FlightSound, TheHornSoundsAtItsNoteWhileTheStallWarningIsOn) {
  FlightSound quiet, warned;
  SoundInput stall = cruise(0.5, 30.0);
  stall.stallWarning = true;
  const std::vector<double> without = mono(play(quiet, cruise(0.5, 30.0), 1.0), 0.2);
  const std::vector<double> with = mono(play(warned, stall, 1.0), 0.2);
  EXPECT_GT(powerAt(with, sound::kHornHz), 100.0 * powerAt(without, sound::kHornHz));
  EXPECT_NEAR(strongestHz(with, 500.0, 3000.0, 5.0), sound::kHornHz, 5.0);
  // And it stops when the warning does.
  stall.stallWarning = false;
  const std::vector<double> after = mono(play(warned, stall, 1.0), 0.5);
  EXPECT_LT(powerAt(after, sound::kHornHz), 0.01 * powerAt(with, sound::kHornHz));
}

TEST(FlightSound, VolumeZeroIsSilenceAndPauseFadesOut) {
  FlightSound muted;
  SoundInput in = cruise(1.0, 80.0);
  in.volume = 0.0;
  const std::vector<float> none = play(muted, in, 1.0);
  EXPECT_TRUE(std::all_of(none.begin(), none.end(), [](float v) { return v == 0.0f; }));

  FlightSound s;
  const std::vector<double> loud = mono(play(s, cruise(1.0, 80.0), 0.5));
  in = cruise(1.0, 80.0);
  in.silent = true;
  const std::vector<double> fading = mono(play(s, in, 0.3));
  const std::vector<double> tail(fading.end() - kRate / 10, fading.end());
  EXPECT_LT(rms(tail), 1e-3 * rms(loud));
  EXPECT_LT(largestStep(fading), largestStep(loud) * 1.1);  // faded, not cut
  // Volume as its square: half the volume is a quarter of the amplitude.
  FlightSound full, half;
  SoundInput h = cruise(0.6, 50.0);
  h.volume = 0.5;
  EXPECT_NEAR(rms(mono(play(half, h, 1.0))) / rms(mono(play(full, cruise(0.6, 50.0), 1.0))), 0.25, 1e-3);
}

TEST(FlightSound, TheSameSeedGivesTheSameSamples) {
  FlightSound a(7), b(7), c(8);
  const SoundInput in = cruise(0.7, 60.0);
  const std::vector<float> x = play(a, in, 0.5), y = play(b, in, 0.5), z = play(c, in, 0.5);
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
}

TEST(FlightSound, TheThrottleMovesWithoutAClick) {
  FlightSound s;
  play(s, cruise(0.0, 0.0), 1.0);
  const std::vector<double> step = mono(play(s, cruise(1.0, 0.0), 3.0));
  const std::vector<double> change(step.begin(), step.begin() + kRate / 5), steady(step.end() - kRate / 2, step.end());
  // A click is a step between two samples larger than the steady sound's own.
  EXPECT_LE(largestStep(change), largestStep(steady));
}

TEST(FlightSound, ACrashThumpsAndTheEngineStops) {
  FlightSound s;
  const std::vector<double> flying = mono(play(s, cruise(1.0, 0.0), 1.0), 0.5);
  SoundInput crash = cruise(1.0, 0.0);
  crash.crashed = true;
  const std::vector<double> after = mono(play(s, crash, 4.0));
  const std::vector<double> hit(after.begin(), after.begin() + kRate / 5), later(after.end() - kRate / 2, after.end());
  EXPECT_GT(powerAt(hit, 60.0) + powerAt(hit, 45.0), 4.0 * (powerAt(flying, 60.0) + powerAt(flying, 45.0)));
  EXPECT_LT(rms(later), 0.01 * rms(flying));
  // Crashed from the start (a run that begins on the ground): no thump.
  FlightSound grounded;
  EXPECT_LT(rms(mono(play(grounded, crash, 0.3))), 1e-6);
}

TEST(FlightSound, TheCockpitMufflesTheEngineAndHearsMoreWind) {
  auto highShare = [](const std::vector<double>& x) {
    double high = 0.0, all = 0.0;
    for (double f = 40.0; f <= 4000.0; f += 20.0) {
      const double p = powerAt(x, f);
      all += p;
      if (f >= 600.0) high += p;
    }
    return high / all;
  };
  FlightSound chase, cockpit;
  SoundInput in = cruise(1.0, 0.0);
  const std::vector<double> outside = mono(play(chase, in, 1.5), 1.0);
  in.cockpit = true;
  const std::vector<double> inside = mono(play(cockpit, in, 1.5), 1.0);
  EXPECT_LT(highShare(inside), 0.5 * highShare(outside));

  // The wind alone (the engine stopped, the thump long gone).
  FlightSound windChase, windCockpit;
  SoundInput wind = cruise(0.0, 60.0);
  wind.crashed = true;
  const double out = rms(mono(play(windChase, wind, 1.0), 0.5));
  wind.cockpit = true;
  const double in2 = rms(mono(play(windCockpit, wind, 1.0), 0.5));
  EXPECT_GT(out, 0.0);
  EXPECT_GE(decibels(in2 / out), 3.0);
}

TEST(FlightSound, TheWindRisesWithAirspeed) {
  SoundInput slow = cruise(0.0, 20.0), fast = cruise(0.0, 90.0);
  slow.crashed = fast.crashed = true;  // the wind alone
  FlightSound a, b;
  const double quiet = rms(mono(play(a, slow, 1.0), 0.5)), loud = rms(mono(play(b, fast, 1.0), 0.5));
  EXPECT_GE(decibels(loud / quiet), 12.0);
}

TEST(FlightSound, EverythingAtOnceStaysWithinFullScale) {
  SoundInput all = cruise(1.0, 150.0);
  all.boost = all.stallWarning = all.cockpit = true;
  FlightSound s;
  const std::vector<float> x = play(s, all, 1.0);
  all.crashed = true;
  const std::vector<float> y = play(s, all, 0.5);
  for (const std::vector<float>* v : {&x, &y}) {
    for (const float f : *v) ASSERT_LE(std::fabs(f), 1.0f);
  }
}

TEST(Wav, SixteenBitPcmWithItsHeader) {
  EXPECT_EQ(pcm16(0.0f), 0);
  EXPECT_EQ(pcm16(1.0f), 32767);
  EXPECT_EQ(pcm16(-1.0f), -32767);
  EXPECT_EQ(pcm16(3.0f), 32767);
  EXPECT_EQ(pcm16(0.5f), 16384);  // 16383.5 rounds away from zero
  const std::string f = wavFile({1, -2, 3, -4}, 2, 48000);
  ASSERT_EQ(f.size(), 44u + 8u);
  EXPECT_EQ(f.substr(0, 4), "RIFF");
  EXPECT_EQ(f.substr(8, 8), "WAVEfmt ");
  EXPECT_EQ(f.substr(36, 4), "data");
  auto u32 = [&f](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(f[at + i]);
    return v;
  };
  EXPECT_EQ(u32(4), 36u + 8u);
  EXPECT_EQ(u32(24), 48000u);            // the sample rate
  EXPECT_EQ(u32(28), 48000u * 2 * 2);    // bytes a second
  EXPECT_EQ(u32(40), 8u);                // the data's bytes
  EXPECT_EQ(static_cast<unsigned char>(f[46]), 0xfe);  // -2, little-endian
  EXPECT_EQ(static_cast<unsigned char>(f[47]), 0xff);
}

}  // namespace
}  // namespace sky

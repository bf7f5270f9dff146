// The `continents` world (terrain preset `--terrain continents`): one height function of (seed, x, z) in
// metres, in layers of the project's gradient noise (core/math/noise.h):
//   continents  octaves at 100, 31 and 9.7 km decide land and sea (about half of each); a smooth
//               profile maps their sum to a sea floor towards -1450 m and lowlands towards 550 m;
//   ranges      a mask (70 and 23 km, inland only) says where mountains stand;
//   ridges      a ridged multifractal ((1 - |n|)^2, 16 to 2 km, each octave weighted by the
//               coarser ones, on ground warped by 4 km so crests wander instead of closing into
//               rings) on a 400 m uplift: ranges of 2000-3000 m, the highest peaks near 4000 m;
//   detail      derivative-damped FBM from 4 km down to 7.8 m, as in Inigo Quilez's "Elevated":
//               each octave is divided by 1 + k^2 |gradient of the height above it|^2, so steep
//               flanks stay smooth and detail gathers on flats, crests and valley floors; a
//               roughness mask (37 km) makes hills in some places, plains in others.
// continents.cpp holds the octave table. Every layer is a Jet (core/math/jet.h), so the gradient
// is exact: the damping's own gradient needs the Hessian of the height above it, which the jets
// carry. Each octave's lattice is turned against the last, so no axis shows. The contract is
// noise.h's: plain IEEE double in one fixed order (sqrt is the only function, and correctly
// rounded on every target), lattice cells as int64 plus a fraction: bit-identical natively and in
// WebAssembly, and as smooth 1e8 m out as at the origin.
#pragma once

#include <cstdint>

#include "core/math/noise.h"
#include "core/terrain/classic_kernel.h"  // SimdPath

namespace sky {

// Points for Continents::sampleBlock, and its working arrays: x, z and count in; the samples out.
struct ContinentsBlock {
  static constexpr int kPoints = 64;  // a multiple of every path's lanes
  int count = 0;                      // points used, at most kPoints
  double x[kPoints], z[kPoints];      // world metres
  // sample(x, z, detailOctaves), and with kept[k] detail octaves (sample's partials[kept[k]]).
  double value[kPoints], ddx[kPoints], ddz[kPoints];
  double keptValue[2][kPoints], keptDdx[2][kPoints], keptDdz[2][kPoints];
  // The detail loop's state (the roughness jet; the damping's slope and curve) and one octave's
  // lattice lookups (continents_kernel.h).
  double roughness[6][kPoints], sx[kPoints], sz[kPoints], cxx[kPoints], cxz[kPoints], czz[kPoints];
  double tx[kPoints], tz[kPoints], gx[4][kPoints], gz[4][kPoints];
  // The octaves of the large shapes and the moisture, per point (Continents::octave's jets).
  double plain[8][6][kPoints];
  double moisture[kPoints];  // out: moistureAt(x, z)
};

class Continents {
 public:
  explicit Continents(std::uint32_t seed);
  std::uint32_t seed() const { return seed_; }

  // Height in metres above sea level and its gradient, every octave.
  NoiseSample sample(double x, double z) const { return sample(x, z, kDetailOctaves); }
  double height(double x, double z) const { return sample(x, z).value; }
  // The same with only the first `detailOctaves` detail octaves (the level of detail's coarse
  // tiles, detailOctavesAt). `partials`, when given, gets kDetailOctaves + 1 samples: [k] is the
  // height with the first k detail octaves, computed on the way, so it equals sample(x, z, k) bit
  // for bit (the next level's height, for the morph; the colours' height). Leaving the finest
  // octaves out changes the height by no more than their amplitudes times kMaxRoughness (times
  // the noise's range, about 1): the coarse levels are the fine world, seen from afar.
  NoiseSample sample(double x, double z, int detailOctaves, NoiseSample* partials = nullptr) const;
  // Detail octaves a tile of `level` evaluates: all at level 0, one fewer per level up, so the
  // finest has about two of the level's cells per wavelength (7.8 m at 4 m cells, 15.6 m at 8 m).
  // sample() and moistureAt() of the block's points in SIMD path `path` (the scalar one where this
  // build or CPU lacks it): the octaves in its lanes (continents_kernel.h), the lattice lookups, the
  // large shapes' profiles and the ridges per point; every path gives sample()'s bits. With
  // `kept` null no partials are kept, and without `moisture` the block's moisture is not computed
  // (the erosion's corners need neither).
  void sampleBlock(ContinentsBlock& block, int detailOctaves, const int kept[2], SimdPath path, bool moisture = true) const;
  static int detailOctavesAt(int level) { return level >= kDetailOctaves ? 0 : kDetailOctaves - (level < 0 ? 0 : level); }
  // Detail octaves the colours see (down to 125 m): the rock on steep ground and the snow line
  // follow the large shapes the same way at every level up to 3 (a 65 km view), so a patch's
  // colours do not change when it hands over to its parent, and small bumps do not flicker
  // between grass and rock; finer variation is the fragment shader's.
  static constexpr int kColourOctaves = 6;
  // The detail's amplitude in metres of octave `i` (0: 4 km wavelength), before the roughness.
  static double detailAmplitude(int i);
  // A moisture-like field in [0, 1] (0 dry, 1 wet) for the colours: two octaves at 45 and 13 km,
  // unrelated to the height.
  double moistureAt(double x, double z) const;

  // Octaves per layer (continents.cpp holds their wavelengths and amplitudes).
  static constexpr int kContinentOctaves = 3, kRangeOctaves = 2, kRidgeOctaves = 4, kDetailOctaves = 10,
                       kMoistureOctaves = 2;
  static constexpr double kMaxRoughness = 2.0;  // the detail's amplitude factor is at most this (in the ranges)

 private:
  // One octave on a turned, scaled, shifted lattice: u = fc x - fs z + shiftU, v = fs x + fc z +
  // shiftV (fc, fs: the frequency times the cosine and sine of the octave's angle; shifts in
  // [0, 1) cells); octave() is its noise (about [-1, 1]) with derivatives in world metres,
  // before the amplitude.
  struct Octave {
    std::uint32_t seed = 0;
    double fc = 0.0, fs = 0.0;
    double shiftU = 0.0, shiftV = 0.0;
    double amplitude = 0.0;
  };
  Jet octave(const Octave& o, double x, double z) const;
  // The height before the detail octaves (land, sea and ranges) and the detail's roughness, given
  // the plain octaves' jets octave(o, x, z) of continent_, ranges_ and roughness_, in that order.
  struct Large {
    Jet height, roughness;
  };
  static constexpr int kLargeOctaves = kContinentOctaves + kRangeOctaves + 1;
  Large largeShapes(double x, double z, const Jet plain[kLargeOctaves]) const;
  // The octave's lattice lookup at the block's first `count` points (continents_kernel::Lattice).
  static void lookUp(const Octave& o, ContinentsBlock& block, int count);
  Jet octave(const Octave& o, const Jet& x, const Jet& z) const;  // on warped ground

  Octave continent_[kContinentOctaves];
  Octave ranges_[kRangeOctaves];
  Octave ridges_[kRidgeOctaves];
  Octave warp_[2];
  Octave roughness_;
  Octave detail_[kDetailOctaves];
  Octave moisture_[kMoistureOctaves];
  std::uint32_t seed_;
};

}  // namespace sky

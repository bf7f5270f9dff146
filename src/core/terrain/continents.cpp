#include "core/terrain/continents.h"

#include <algorithm>  // std::clamp, std::fill
#include <cmath>      // std::sqrt: IEEE 754 requires it correctly rounded (SSE2 sqrtsd, wasm f64.sqrt)

#include "core/terrain/continents_kernel.h"

namespace sky {

namespace {

// ---- The octave table -----------------------------------------------------------------------
// Wavelengths in metres; amplitudes in each layer's own unit: continents, ranges, moisture are
// dimensionless sums of noise (about [-1, 1] per octave), ridges the weights of a sum that
// reaches 1 where every crest meets, detail metres (before the roughness mask).
//
//   layer       wavelengths                                   amplitudes
//   continents  100 km, 31 km, 9.7 km                         1, 0.45, 0.2
//   ranges      70 km, 23 km                                  1, 0.5
//   warp        30 km (two: x and z)                          4 km (the ridges' ground shifts)
//   ridges      16, 8, 4, 2 km                                8/15, 4/15, 2/15, 1/15 (sum squared,
//                                                             x 3200 m, on a 400 m uplift)
//   roughness   37 km                                         1
//   detail      4000, 2000, 1000, 500, 250, 125, 62.5, 31,    320 m, halving each octave
//               15.6, 7.8 m                                   (0.6 m at 7.8 m)
//   moisture    45 km, 13 km                                  1, 0.5
// The finest octaves a 4 m grid could still show (2-4 m) are left out for now.
struct OctaveSpec {
  double wavelength;
  double amplitude;
};

constexpr OctaveSpec kContinentSpec[Continents::kContinentOctaves] = {{100000.0, 1.0}, {31000.0, 0.45}, {9700.0, 0.2}};
constexpr OctaveSpec kRangeSpec[Continents::kRangeOctaves] = {{70000.0, 1.0}, {23000.0, 0.5}};
constexpr OctaveSpec kRidgeSpec[Continents::kRidgeOctaves] = {
    {16000.0, 8.0 / 15.0}, {8000.0, 4.0 / 15.0}, {4000.0, 2.0 / 15.0}, {2000.0, 1.0 / 15.0}};
constexpr double kWarpWavelength = 30000.0, kWarp = 4000.0;
constexpr OctaveSpec kRoughnessSpec = {37000.0, 1.0};
constexpr double kDetailWavelength = 4000.0, kDetailAmplitude = 320.0;  // the first detail octave
constexpr OctaveSpec kMoistureSpec[Continents::kMoistureOctaves] = {{45000.0, 1.0}, {13000.0, 0.5}};

// ---- Shapes ---------------------------------------------------------------------------------

// The coastal profile of the continent sum c: kProfileScale * (g((c - kProfileCentre) /
// kProfileWidth) - g(-kProfileCentre / kProfileWidth)) with the sigmoid g(u) = u / sqrt(1 + u^2):
// smooth to every order, 0 at the coast (c = 0), rising about 3.6 m per 0.001 of c there; the sea
// floor levels out towards -1450 m, the lowlands towards +550 m.
constexpr double kProfileScale = 1000.0, kProfileCentre = -0.1, kProfileWidth = 0.2;
// Inland: 0 at the coast, 1 from c = 0.25 on. Ranges stand only from c = 0.06 on.
constexpr double kInlandFrom = 0.02, kInlandTo = 0.25, kRangeInlandFrom = 0.06, kRangeInlandTo = 0.3;
constexpr double kRangeFrom = 0.05, kRangeTo = 0.35;  // the range field's ramp to the full mask
// Ranges: the ground lifts by kUplift, and the ridges' sum (squared: wide valleys, sharp crests)
// adds up to kRidgeHeight where every octave's crest meets.
constexpr double kUplift = 400.0, kRidgeHeight = 3200.0;
// Ridges run along the contour n = -kRidgeOffset, not n = 0 (which passes through every lattice
// point and, where two corners' gradients are both across an edge, along the edge: straight lines).
constexpr double kRidgeOffset = 0.2;
// A ridge octave counts fully where the coarser ones' signal is above this (less below: spurs
// branch off crests, valleys stay smooth).
constexpr double kRidgeWeightFull = 0.5;
// The detail's amplitude factor: plains 0.15 to hills 1, times 0.4 at the coast to 1 inland;
// in the ranges it blends to kRangeRoughness.
constexpr double kPlainsRoughness = 0.15, kCoastRoughness = 0.4, kRangeRoughness = Continents::kMaxRoughness;
constexpr double kHillsFrom = -0.2, kHillsTo = 0.3;
// k in the damping weight 1 / (1 + k^2 |gradient so far|^2): an octave above ground sloping 0.5 counts 64 %.
constexpr double kDamping = 1.5;
constexpr double kMoistureGain = 1.2;  // moisture = 0.5 + gain * (moisture octaves), clamped to [0, 1]

// The sigmoid g(u) = u / sqrt(1 + u^2) and its derivatives r^3 and -3 u r^5 (r = 1 / sqrt(1 + u^2)).
Jet sigmoid(const Jet& u) {
  const double r = 1.0 / std::sqrt(1.0 + u.value * u.value);
  const double r3 = r * r * r;
  return chain(u, u.value * r, r3, -3.0 * u.value * r3 * r * r);
}

double sigmoid(double u) { return u / std::sqrt(1.0 + u * u); }

// 0 below `lo`, 1 above `hi`, the quintic fade between (C2: the Hessian, which the damping
// uses, has no jump either).
Jet ramp(const Jet& u, double lo, double hi) {
  const double span = hi - lo;
  const double t = (u.value - lo) / span;
  if (t <= 0.0) return constantJet(0.0);
  if (t >= 1.0) return constantJet(1.0);
  return chain(u, fade(t), fadeDerivative(t) / span, fadeSecondDerivative(t) / (span * span));
}

// Ridged noise (1 - |n + offset|)^2: 1 on the crest (a crease: sharp ridges), falling away.
Jet ridge(const Jet& n) {
  const double v = n.value + kRidgeOffset;
  const double a = v < 0.0 ? -v : v;
  const double sign = v < 0.0 ? -1.0 : 1.0;
  return chain(n, (1.0 - a) * (1.0 - a), -2.0 * (1.0 - a) * sign, 2.0);
}

// n(u, v), given with derivatives in u and v, as a function of x and z through the jets u and v.
Jet compose(const Jet& n, const Jet& u, const Jet& v) {
  Jet j;
  j.value = n.value;
  j.ddx = n.ddx * u.ddx + n.ddz * v.ddx;
  j.ddz = n.ddx * u.ddz + n.ddz * v.ddz;
  j.dxx = n.dxx * u.ddx * u.ddx + 2.0 * n.dxz * u.ddx * v.ddx + n.dzz * v.ddx * v.ddx + n.ddx * u.dxx + n.ddz * v.dxx;
  j.dxz = n.dxx * u.ddx * u.ddz + n.dxz * (u.ddx * v.ddz + u.ddz * v.ddx) + n.dzz * v.ddx * v.ddz + n.ddx * u.dxz +
          n.ddz * v.dxz;
  j.dzz = n.dxx * u.ddz * u.ddz + 2.0 * n.dxz * u.ddz * v.ddz + n.dzz * v.ddz * v.ddz + n.ddx * u.dzz + n.ddz * v.dzz;
  return j;
}

// The moisture from its octaves' sum m, clamped to [0, 1].
double moistureFrom(double m) {
  const double v = 0.5 + kMoistureGain * m;
  return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}

bool isZero(const Jet& j) {
  return j.value == 0.0 && j.ddx == 0.0 && j.ddz == 0.0 && j.dxx == 0.0 && j.dxz == 0.0 && j.dzz == 0.0;
}

}  // namespace

Continents::Continents(std::uint32_t seed) : seed_(seed) {
  // Each octave turns its lattice by a further 36.87 degrees (the 3-4-5 triangle's angle,
  // cos 0.8, sin 0.6), shifts it by a fraction of a cell (else every octave would be 0 at the
  // origin, which would always be on the coast), and hashes with a seed of its own.
  double c = 1.0, s = 0.0;
  int index = 0;
  const auto next = [&](double wavelength, double amplitude) {
    Octave o;
    o.seed = octaveSeed(seed, 1000 + index++);
    o.fc = c / wavelength;
    o.fs = s / wavelength;
    o.amplitude = amplitude;
    o.shiftU = static_cast<double>(latticeHash(o.seed, 1, 0) >> 8) * 0x1p-24;
    o.shiftV = static_cast<double>(latticeHash(o.seed, 0, 1) >> 8) * 0x1p-24;
    const double turned = c * 0.8 - s * 0.6;
    s = s * 0.8 + c * 0.6;
    c = turned;
    return o;
  };
  for (int i = 0; i < kContinentOctaves; ++i) continent_[i] = next(kContinentSpec[i].wavelength, kContinentSpec[i].amplitude);
  for (int i = 0; i < kRangeOctaves; ++i) ranges_[i] = next(kRangeSpec[i].wavelength, kRangeSpec[i].amplitude);
  for (int i = 0; i < kRidgeOctaves; ++i) ridges_[i] = next(kRidgeSpec[i].wavelength, kRidgeSpec[i].amplitude);
  for (Octave& o : warp_) o = next(kWarpWavelength, 1.0);
  roughness_ = next(kRoughnessSpec.wavelength, kRoughnessSpec.amplitude);
  double wavelength = kDetailWavelength, amplitude = kDetailAmplitude;
  for (int i = 0; i < kDetailOctaves; ++i) {
    detail_[i] = next(wavelength, amplitude);
    wavelength *= 0.5;
    amplitude *= 0.5;
  }
  for (int i = 0; i < kMoistureOctaves; ++i) moisture_[i] = next(kMoistureSpec[i].wavelength, kMoistureSpec[i].amplitude);
}

Jet Continents::octave(const Octave& o, const Jet& x, const Jet& z) const {
  const Jet u = o.fc * x - o.fs * z + constantJet(o.shiftU), v = o.fs * x + o.fc * z + constantJet(o.shiftV);
  return compose(perlinNoiseJet(o.seed, u.value, v.value), u, v);
}

Jet Continents::octave(const Octave& o, double x, double z) const {
  // The rotated octave's lattice coordinates, and the chain rule back to world x and z.
  const double fc = o.fc, fs = o.fs;
  const Jet n = perlinNoiseJet(o.seed, fc * x - fs * z + o.shiftU, fs * x + fc * z + o.shiftV);
  Jet w;
  w.value = n.value;
  w.ddx = fc * n.ddx + fs * n.ddz;
  w.ddz = fc * n.ddz - fs * n.ddx;
  w.dxx = fc * fc * n.dxx + 2.0 * fc * fs * n.dxz + fs * fs * n.dzz;
  w.dxz = fc * fs * (n.dzz - n.dxx) + (fc * fc - fs * fs) * n.dxz;
  w.dzz = fs * fs * n.dxx - 2.0 * fc * fs * n.dxz + fc * fc * n.dzz;
  return w;
}

double Continents::detailAmplitude(int i) { return std::ldexp(kDetailAmplitude, -i); }

Continents::Large Continents::largeShapes(double x, double z, const Jet plain[kLargeOctaves]) const {
  // Land and sea.
  Jet continent;
  for (int i = 0; i < kContinentOctaves; ++i) continent = continent + continent_[i].amplitude * plain[i];
  const Jet profile = sigmoid((1.0 / kProfileWidth) * (continent - constantJet(kProfileCentre)));
  const Jet base = kProfileScale * (profile - constantJet(sigmoid(-kProfileCentre / kProfileWidth)));
  const Jet inland = ramp(continent, kInlandFrom, kInlandTo);

  // Mountain ranges, inland where the range field is high: a ridged multifractal on an uplift.
  Jet rangeField;
  for (int i = 0; i < kRangeOctaves; ++i) rangeField = rangeField + ranges_[i].amplitude * plain[kContinentOctaves + i];
  const Jet mask = ramp(rangeField, kRangeFrom, kRangeTo) * ramp(continent, kRangeInlandFrom, kRangeInlandTo);
  Jet mountains;
  if (!isZero(mask)) {  // most of the world: no ranges, no ridges to evaluate
    // The ridges' ground is warped by a few km, so their crests wander instead of closing into
    // the rings that the noise's zero contours draw.
    const Jet wx = Jet{x, 1.0, 0.0, 0.0, 0.0, 0.0} + kWarp * octave(warp_[0], x, z);
    const Jet wz = Jet{z, 0.0, 1.0, 0.0, 0.0, 0.0} + kWarp * octave(warp_[1], x, z);
    Jet ridges, weight = constantJet(1.0);
    for (const Octave& o : ridges_) {
      const Jet signal = ridge(octave(o, wx, wz)) * weight;
      ridges = ridges + o.amplitude * signal;
      weight = ramp(signal, 0.0, kRidgeWeightFull);
    }
    mountains = mask * (constantJet(kUplift) + kRidgeHeight * (ridges * ridges));
  }

  // The detail's amplitude: hills or plains, calmer at the coast, rugged in the ranges.
  const Jet hills = ramp(plain[kLargeOctaves - 1], kHillsFrom, kHillsTo);
  const Jet open = (constantJet(kPlainsRoughness) + (1.0 - kPlainsRoughness) * hills) *
                   (constantJet(kCoastRoughness) + (1.0 - kCoastRoughness) * inland);
  const Jet roughness = open + mask * (constantJet(kRangeRoughness) - open);
  return {base + mountains, roughness};
}

NoiseSample Continents::sample(double x, double z, int detailOctaves, NoiseSample* partials) const {
  Jet plain[kLargeOctaves];
  for (int i = 0; i < kContinentOctaves; ++i) plain[i] = octave(continent_[i], x, z);
  for (int i = 0; i < kRangeOctaves; ++i) plain[kContinentOctaves + i] = octave(ranges_[i], x, z);
  plain[kLargeOctaves - 1] = octave(roughness_, x, z);
  const auto [large, roughness] = largeShapes(x, z, plain);

  // Derivative-damped detail ("Elevated"): slope is k times the gradient of the undamped height
  // so far (base, mountains and the detail octaves up to this one) and curve its Jacobian, k
  // times the Hessian; each octave t counts with the weight w = 1 / (1 + |slope|^2), whose
  // gradient is -2 w^2 curve slope.
  double sx = kDamping * large.ddx, sz = kDamping * large.ddz;
  double cxx = kDamping * large.dxx, cxz = kDamping * large.dxz, czz = kDamping * large.dzz;
  NoiseSample out{large.value, large.ddx, large.ddz};
  detailOctaves = std::clamp(detailOctaves, 0, kDetailOctaves);
  for (int i = 0; i < detailOctaves; ++i) {
    if (partials != nullptr) partials[i] = out;
    const Octave& o = detail_[i];
    const Jet t = roughness * (o.amplitude * octave(o, x, z));
    sx += kDamping * t.ddx;
    sz += kDamping * t.ddz;
    cxx += kDamping * t.dxx;
    cxz += kDamping * t.dxz;
    czz += kDamping * t.dzz;
    const double w = 1.0 / (1.0 + sx * sx + sz * sz);
    const double wx = -2.0 * w * w * (cxx * sx + cxz * sz);
    const double wz = -2.0 * w * w * (cxz * sx + czz * sz);
    out.value += t.value * w;
    out.ddx += t.ddx * w + t.value * wx;
    out.ddz += t.ddz * w + t.value * wz;
  }
  if (partials != nullptr) std::fill(partials + detailOctaves, partials + kDetailOctaves + 1, out);
  return out;
}

void Continents::lookUp(const Octave& o, ContinentsBlock& b, int count) {
  // As octave() and perlinNoiseJet form it.
  for (int i = 0; i < count; ++i) {
    const LatticeAxis ax = latticeAxis(o.fc * b.x[i] - o.fs * b.z[i] + o.shiftU);
    const LatticeAxis az = latticeAxis(o.fs * b.x[i] + o.fc * b.z[i] + o.shiftV);
    b.tx[i] = ax.t;
    b.tz[i] = az.t;
    const std::uint32_t g[4] = {latticeHash(o.seed, ax.cell, az.cell) & 7u, latticeHash(o.seed, ax.cell + 1, az.cell) & 7u,
                                latticeHash(o.seed, ax.cell, az.cell + 1) & 7u, latticeHash(o.seed, ax.cell + 1, az.cell + 1) & 7u};
    for (int k = 0; k < 4; ++k) {
      b.gx[k][i] = kGradX[g[k]];
      b.gz[k][i] = kGradZ[g[k]];
    }
  }
}

void Continents::sampleBlock(ContinentsBlock& b, int detailOctaves, const int kept[2], SimdPath path, bool moisture) const {
  const continents_kernel::Kernel& kernel = continents_kernel::kernelFor(path);
  // Whole lanes: the padding repeats the last point (evaluated, unused).
  const int count = (b.count + kernel.lanes - 1) / kernel.lanes * kernel.lanes;
  for (int i = b.count; i < count; ++i) {
    b.x[i] = b.x[b.count - 1];
    b.z[i] = b.z[b.count - 1];
  }
  const continents_kernel::Lattice lattice{b.tx, b.tz, {b.gx[0], b.gx[1], b.gx[2], b.gx[3]}, {b.gz[0], b.gz[1], b.gz[2], b.gz[3]}};
  // The lattice lookup in lanes where the path has it and every cell is below 2^31 in size (the
  // lanes' integers): an octave's |u|, |v| are at most (|fc| + |fs|) (|x| + |z|) + 1.
  const continents_kernel::LatticeOut lookUpOut{b.tx, b.tz, {b.gx[0], b.gx[1], b.gx[2], b.gx[3]}, {b.gz[0], b.gz[1], b.gz[2], b.gz[3]}};
  double reach = 0.0;
  for (int i = 0; i < count; ++i) reach = std::max(reach, std::fabs(b.x[i]) + std::fabs(b.z[i]));
  const auto lookUpOctave = [&](const Octave& o) {
    if (kernel.lookUp != nullptr && (std::fabs(o.fc) + std::fabs(o.fs)) * reach + 2.0 < 0x1p31) {
      kernel.lookUp({o.seed, o.fc, o.fs, o.shiftU, o.shiftV}, b.x, b.z, count, lookUpOut);
    } else {
      lookUp(o, b, count);
    }
  };
  const auto terms = [](const Octave& o) {
    return continents_kernel::OctaveTerms{o.fc,        o.fs,        o.fc * o.fc, o.fs * o.fs, 2.0 * o.fc * o.fs,
                                          o.fc * o.fs, o.fc * o.fc - o.fs * o.fs, o.amplitude, kDamping};
  };
  // The plain octaves in lanes: the large shapes' (continents, ranges, roughness), the moisture's.
  const Octave* plain[8] = {&continent_[0], &continent_[1], &continent_[2], &ranges_[0],
                            &ranges_[1],    &roughness_,    &moisture_[0],  &moisture_[1]};
  static_assert(kLargeOctaves + kMoistureOctaves == 8, "the plain octaves: continents, ranges, roughness, moisture");
  const int plainOctaves = moisture ? 8 : kLargeOctaves;
  for (int k = 0; k < plainOctaves; ++k) {
    lookUpOctave(*plain[k]);
    double* const jet[6] = {b.plain[k][0], b.plain[k][1], b.plain[k][2], b.plain[k][3], b.plain[k][4], b.plain[k][5]};
    kernel.octave(terms(*plain[k]), lattice, count, jet);
  }
  for (int i = 0; i < count; ++i) {
    Jet octaves[kLargeOctaves];
    for (int k = 0; k < kLargeOctaves; ++k) {
      octaves[k] = {b.plain[k][0][i], b.plain[k][1][i], b.plain[k][2][i], b.plain[k][3][i], b.plain[k][4][i], b.plain[k][5][i]};
    }
    const auto [large, roughness] = largeShapes(b.x[i], b.z[i], octaves);
    const double r[6] = {roughness.value, roughness.ddx, roughness.ddz, roughness.dxx, roughness.dxz, roughness.dzz};
    for (int k = 0; k < 6; ++k) b.roughness[k][i] = r[k];
    b.sx[i] = kDamping * large.ddx;
    b.sz[i] = kDamping * large.ddz;
    b.cxx[i] = kDamping * large.dxx;
    b.cxz[i] = kDamping * large.dxz;
    b.czz[i] = kDamping * large.dzz;
    b.value[i] = large.value;
    b.ddx[i] = large.ddx;
    b.ddz[i] = large.ddz;
    // moistureAt: the octaves' values (perlinNoiseJet's value is perlinNoise's, bit for bit).
    if (!moisture) continue;
    double m = 0.0;
    for (int k = 0; k < kMoistureOctaves; ++k) m += moisture_[k].amplitude * b.plain[kLargeOctaves + k][0][i];
    b.moisture[i] = moistureFrom(m);
  }
  const continents_kernel::State state{{b.roughness[0], b.roughness[1], b.roughness[2], b.roughness[3], b.roughness[4], b.roughness[5]},
                                       b.sx, b.sz, b.cxx, b.cxz, b.czz, b.value, b.ddx, b.ddz};
  const auto keep = [&](int octaves) {
    for (int k = 0; kept != nullptr && k < 2; ++k) {
      if (std::clamp(kept[k], 0, kDetailOctaves) != octaves) continue;
      std::copy(b.value, b.value + count, b.keptValue[k]);
      std::copy(b.ddx, b.ddx + count, b.keptDdx[k]);
      std::copy(b.ddz, b.ddz + count, b.keptDdz[k]);
    }
  };
  detailOctaves = std::clamp(detailOctaves, 0, kDetailOctaves);
  for (int octave = 0; octave < detailOctaves; ++octave) {
    keep(octave);
    lookUpOctave(detail_[octave]);
    kernel.addOctave(terms(detail_[octave]), lattice, count, state);
  }
  for (int octaves = detailOctaves; octaves <= kDetailOctaves; ++octaves) keep(octaves);
}

double Continents::moistureAt(double x, double z) const {
  double m = 0.0;
  for (const Octave& o : moisture_) m += o.amplitude * perlinNoise(o.seed, o.fc * x - o.fs * z + o.shiftU, o.fs * x + o.fc * z + o.shiftV).value;
  return moistureFrom(m);
}

}  // namespace sky

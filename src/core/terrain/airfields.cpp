#include "core/terrain/airfields.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <unordered_map>

#include "core/math/cell_hash.h"

namespace sky {

using namespace airfield;

namespace {

// The airfields' hashes are their own, apart from the forests' (which hash the same seed by cell).
constexpr std::uint32_t kSalt = 0x41f1e1d5u;

// sin and cos of x in [-pi/2, pi/2] by their Taylor series to x^17 (error under 1e-11), in plain
// additions and multiplications: the same bits on every target, where a library's sin may not be.
void sinCos(double x, double& s, double& c) {
  const double x2 = x * x;
  double ps = 1.0 / 355687428096000.0, pc = 1.0 / 20922789888000.0;  // 1/17!, 1/16!
  const double sinTerms[] = {-1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0, 1.0 / 362880.0,
                             -1.0 / 5040.0, 1.0 / 120.0, -1.0 / 6.0, 1.0};
  const double cosTerms[] = {-1.0 / 87178291200.0, 1.0 / 479001600.0, -1.0 / 3628800.0, 1.0 / 40320.0,
                             -1.0 / 720.0, 1.0 / 24.0, -1.0 / 2.0, 1.0};
  for (int i = 0; i < 8; ++i) {
    ps = ps * x2 + sinTerms[i];
    pc = pc * x2 + cosTerms[i];
  }
  s = ps * x;
  c = pc;
}

// The unit (x, z) of compass heading `degrees` in [0, 180): north is -z, east +x.
glm::dvec2 headingDirection(int degrees) {
  constexpr double kPi = 3.14159265358979323846;
  // sin(h) = cos(h - 90), cos(h) = -sin(h - 90), with h - 90 in [-90, 90).
  double s, c;
  sinCos((degrees - 90) * (kPi / 180.0), s, c);
  const double x = c, z = s;  // (sin h, -cos h)
  const double length = std::sqrt(x * x + z * z);
  return {x / length, z / length};
}

struct Footprint {
  double min = INFINITY, max = -INFINITY, sum = 0.0;
  int count = 0;
};

// Judges a candidate: false where its land is sea, beach, high ground or too rough; else its
// roughness (the footprint's highest less its lowest) and elevation (the footprint's mean).
bool judge(const Airfields::Land& land, Airfield& f, double& roughness) {
  const glm::dvec2 across = f.across();
  const double a = f.length / 2 + kShoulder, b = f.width / 2 + kShoulder;
  const auto at = [&](double u, double v) { return land(f.centre.x + u * f.along.x + v * across.x, f.centre.y + u * f.along.y + v * across.y); };
  Footprint fp;
  const int steps = static_cast<int>(std::ceil(2.0 * a / 150.0));
  // The centre line first (a sea cell fails at its first sample), then the shoulders' edges.
  for (const double v : {0.0, -b, b}) {
    for (int i = 0; i <= steps; ++i) {
      const double h = at(-a + 2.0 * a * i / steps, v);
      if (!(h >= kLowest && h <= kHighest)) return false;
      fp.min = std::min(fp.min, h);
      fp.max = std::max(fp.max, h);
      if (fp.max - fp.min > kRoughest) return false;
      fp.sum += h;
      ++fp.count;
    }
  }
  f.elevation = fp.sum / fp.count;
  // The land where the blend ends: close to the flat's level, and no sea.
  const double ea = a + kBlend, eb = b + kBlend;
  const double ring[][2] = {{ea, 0}, {-ea, 0}, {0, eb}, {0, -eb}, {a + 0.7 * kBlend, b + 0.7 * kBlend},
                            {-a - 0.7 * kBlend, b + 0.7 * kBlend}, {a + 0.7 * kBlend, -b - 0.7 * kBlend},
                            {-a - 0.7 * kBlend, -b - 0.7 * kBlend}};
  for (const auto& p : ring) {
    const double h = at(p[0], p[1]);
    if (!(h > 2.0) || std::abs(h - f.elevation) > kSurrounding) return false;
  }
  roughness = fp.max - fp.min;
  return true;
}

double sign(double v) { return v < 0.0 ? -1.0 : 1.0; }

}  // namespace

int Airfield::lowNumber() const {
  const int n = (headingDegrees + 5) / 10;  // 0..18
  return n == 0 ? 18 : n;
}

std::string Airfield::runwayName() const {
  const int low = lowNumber(), high = low + 18;
  const auto two = [](int n) { return std::string(1, static_cast<char>('0' + n / 10)) + static_cast<char>('0' + n % 10); };
  return two(low) + "/" + two(high);
}

RunwayStart lineUp(const Airfield& field) {
  const glm::dvec2 at = field.centre - field.along * (0.5 * field.length - kLineUpInset);
  return {glm::dvec3(at.x, field.elevation, at.y), std::atan2(field.along.y, field.along.x)};
}

std::string airfieldName(std::uint32_t seed, const Airfield& field) {
  static const char* const kSyllables[] = {"al",  "an",  "bar", "bel", "cor", "dal", "dun", "el",  "fal",
                                           "gar", "hel", "is",  "kel", "lin", "mar", "nor", "or",  "pen",
                                           "ros", "sel", "tam", "tor", "ul",  "ven", "wen", "yar"};
  constexpr std::uint64_t kCount = sizeof kSyllables / sizeof kSyllables[0];
  CellHash hash(seed ^ kSalt ^ 0x5a5au, field.cellX, field.cellZ);
  const int syllables = hash.next() % 10 < 7 ? 2 : 3;
  std::string name;
  for (int i = 0; i < syllables; ++i) name += kSyllables[hash.next() % kCount];
  name[0] = static_cast<char>(name[0] - 'a' + 'A');
  return name;
}

FlatWeight flatWeight(const Airfield& f, double x, double z) {
  const double dx = x - f.centre.x, dz = z - f.centre.y;
  const glm::dvec2 across = f.across();
  const double u = dx * f.along.x + dz * f.along.y, v = dx * across.x + dz * across.y;
  const double eu = std::max(std::abs(u) - (f.length / 2 + kShoulder), 0.0);
  const double ev = std::max(std::abs(v) - (f.width / 2 + kShoulder), 0.0);
  if (eu == 0.0 && ev == 0.0) return {1.0, 0.0, 0.0};
  const double d2 = eu * eu + ev * ev;
  if (d2 >= kBlend * kBlend) return {};
  const double d = std::sqrt(d2), t = d / kBlend;
  // 1 - smoothstep(t), and its slope along the distance from the flat.
  const double slope = -6.0 * t * (1.0 - t) / kBlend / d;
  const double gu = eu * sign(u), gv = ev * sign(v);  // the distance's gradient times d, in (along, across)
  return {1.0 - t * t * (3.0 - 2.0 * t), slope * (gu * f.along.x + gv * across.x), slope * (gu * f.along.y + gv * across.y)};
}

RunwayPlace runwayPlace(const Airfield& f, double x, double z) {
  const double dx = x - f.centre.x, dz = z - f.centre.y;
  const glm::dvec2 across = f.across();
  RunwayPlace p;
  p.along = dx * f.along.x + dz * f.along.y;
  p.across = dx * across.x + dz * across.y;
  p.paved = std::abs(p.along) <= f.length / 2 && std::abs(p.across) <= f.width / 2;
  p.flat = std::abs(p.along) <= f.length / 2 + kShoulder && std::abs(p.across) <= f.width / 2 + kShoulder;
  return p;
}

bool inClearing(const Airfield& f, double x, double z) {
  const double dx = x - f.centre.x, dz = z - f.centre.y;
  const glm::dvec2 across = f.across();
  return std::abs(dx * f.along.x + dz * f.along.y) <= f.length / 2 + kClearingEnds &&
         std::abs(dx * across.x + dz * across.y) <= f.width / 2 + kClearingSides;
}

NoiseSample levelGround(const FlatWeight& w, double elevation, const NoiseSample& land) {
  if (w.weight == 0.0) return land;
  const double rise = elevation - land.value;
  return {land.value + w.weight * rise, (1.0 - w.weight) * land.ddx + rise * w.ddx, (1.0 - w.weight) * land.ddz + rise * w.ddz};
}

NoiseSample levelGround(const Airfield& f, double x, double z, const NoiseSample& land) {
  return levelGround(flatWeight(f, x, z), f.elevation, land);
}

struct Airfields::Cache {
  struct Entry {
    bool has = false;
    Airfield field;
  };
  struct CellHashOf {
    std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& c) const {
      return static_cast<std::size_t>(static_cast<std::uint64_t>(c.first) * 0x9e3779b97f4a7c15ull ^
                                      static_cast<std::uint64_t>(c.second) * 0xc2b2ae3d27d4eb4full);
    }
  };
  std::mutex mutex;
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, Entry, CellHashOf> cells;
};

Airfields::Airfields(std::uint32_t seed) : seed_(seed), cache_(std::make_shared<Cache>()) {}

bool Airfields::place(std::uint32_t seed, const Land& land, std::int64_t cx, std::int64_t cz, Airfield& out) {
  CellHash hash(seed ^ kSalt, cx, cz);
  bool found = false;
  double best = INFINITY;
  for (int k = 0; k < kCandidates; ++k) {
    Airfield f;
    f.cellX = cx;
    f.cellZ = cz;
    const double span = kCell - 2.0 * kMargin;
    f.centre = {static_cast<double>(cx) * kCell + kMargin + hash.unitDouble() * span,
                static_cast<double>(cz) * kCell + kMargin + hash.unitDouble() * span};
    f.headingDegrees = static_cast<int>(hash.next() % 180);
    f.along = headingDirection(f.headingDegrees);
    f.length = kShortest + 50.0 * static_cast<double>(hash.next() % (static_cast<int>((kLongest - kShortest) / 50.0) + 1));
    f.width = f.length < 1000.0 ? 23.0 : f.length < 1600.0 ? 30.0 : 45.0;
    // The flattest wins, a longer runway given a little of its length's credit.
    double roughness;
    if (judge(land, f, roughness) && roughness - 0.004 * f.length < best) {
      best = roughness - 0.004 * f.length;
      out = f;
      found = true;
    }
  }
  return found;
}

bool Airfields::inCell(const Land& land, std::int64_t cx, std::int64_t cz, Airfield& out) const {
  const auto key = std::make_pair(cx, cz);
  {
    std::lock_guard<std::mutex> lock(cache_->mutex);
    const auto found = cache_->cells.find(key);
    if (found != cache_->cells.end()) {
      out = found->second.field;
      return found->second.has;
    }
  }
  // Decided outside the lock (two threads may both decide a cell: the same answer).
  Cache::Entry e;
  e.has = place(seed_, land, cx, cz, e.field);
  std::lock_guard<std::mutex> lock(cache_->mutex);
  if (cache_->cells.size() > 16384) cache_->cells.clear();  // a very long flight: keep the memory bounded
  cache_->cells.emplace(key, e);
  out = e.field;
  return e.has;
}

void Airfields::near(const Land& land, double minX, double minZ, double maxX, double maxZ, std::vector<Airfield>& out) const {
  out.clear();
  // Beyond 1e15 m (or not a number) there is no world to place anything in: the cells' indices would overflow.
  for (const double v : {minX, minZ, maxX, maxZ}) {
    if (!(std::abs(v) <= 1e15)) return;
  }
  // A centre keeps kMargin from its cell's edges: only cells within kReach - kMargin of the rectangle can reach it.
  const double pad = std::max(kReach - kMargin, 0.0);
  const auto cellOf = [](double v) { return static_cast<std::int64_t>(std::floor(v / kCell)); };
  for (std::int64_t cz = cellOf(minZ - pad); cz <= cellOf(maxZ + pad); ++cz) {
    for (std::int64_t cx = cellOf(minX - pad); cx <= cellOf(maxX + pad); ++cx) {
      Airfield f;
      if (!inCell(land, cx, cz, f)) continue;
      if (f.centre.x + kReach < minX || f.centre.x - kReach > maxX || f.centre.y + kReach < minZ || f.centre.y - kReach > maxZ) continue;
      out.push_back(f);
    }
  }
}

}  // namespace sky

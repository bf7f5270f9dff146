#include "core/sim/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/math/fnv.h"

namespace sky {

namespace {

constexpr char kMagic[4] = {'S', 'K', 'Y', 'R'};
constexpr int kQuanta = 4096;  // 1 / kInputQuantum

// The bits of FlightInput a change carries: the axes, then the lever and the two switches.
enum : std::uint8_t { kThrottle = 1, kYaw = 2, kPitch = 4, kRoll = 8, kLever = 16, kBoost = 32, kBrakes = 64 };

double onGrid(double v) {
  if (!std::isfinite(v)) return 0.0;
  return std::round(std::clamp(v, -1.0, 1.0) * kQuanta) / kQuanta;  // exact: a power of two
}

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : bytes(out) {}
  void byte(std::uint8_t b) { bytes.push_back(b); }
  void varint(std::uint64_t v) {
    for (; v >= 0x80; v >>= 7) byte(static_cast<std::uint8_t>(v | 0x80));
    byte(static_cast<std::uint8_t>(v));
  }
  void signedVarint(std::int64_t v) { varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) byte(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double d) {
    std::uint64_t v;
    std::memcpy(&v, &d, sizeof v);
    for (int i = 0; i < 8; ++i) byte(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& bytes;
};

class Reader {
 public:
  Reader(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {}
  bool failed() const { return failed_; }
  std::size_t at() const { return at_; }
  std::uint8_t byte() {
    if (at_ >= n_) return failed_ = true, 0;
    return p_[at_++];
  }
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t b = byte();
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
    return failed_ = true, 0;
  }
  std::int64_t signedVarint() {
    const std::uint64_t v = varint();
    return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1);
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(byte()) << (8 * i);
    return v;
  }
  double f64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(byte()) << (8 * i);
    double d;
    std::memcpy(&d, &v, sizeof d);
    return d;
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_, at_ = 0;
  bool failed_ = false;
};

void writeInputChange(Writer& w, const FlightInput& was, const FlightInput& now) {
  const double FlightInput::*axes[] = {&FlightInput::throttle, &FlightInput::yaw, &FlightInput::pitch, &FlightInput::roll,
                                       &FlightInput::lever};
  std::uint8_t mask = 0;
  for (int i = 0; i < 5; ++i) mask |= was.*axes[i] != now.*axes[i] ? (1u << i) : 0u;
  if (was.boost != now.boost) mask |= kBoost;
  if (was.brakes != now.brakes) mask |= kBrakes;
  w.byte(mask);
  for (int i = 0; i < 5; ++i) {
    if (mask & (1u << i)) w.signedVarint(static_cast<std::int64_t>(now.*axes[i] * kQuanta) - static_cast<std::int64_t>(was.*axes[i] * kQuanta));
  }
}

bool readInputChange(Reader& r, FlightInput& input) {
  double FlightInput::*axes[] = {&FlightInput::throttle, &FlightInput::yaw, &FlightInput::pitch, &FlightInput::roll,
                                 &FlightInput::lever};
  const std::uint8_t mask = r.byte();
  if (mask & 0x80) return false;
  for (int i = 0; i < 5; ++i) {
    if (!(mask & (1u << i))) continue;
    const std::int64_t q = static_cast<std::int64_t>(input.*axes[i] * kQuanta) + r.signedVarint();
    if (q < -kQuanta || q > kQuanta) return false;
    input.*axes[i] = static_cast<double>(q) / kQuanta;
  }
  if (mask & kBoost) input.boost = !input.boost;
  if (mask & kBrakes) input.brakes = !input.brakes;
  return true;
}

// The flight's state, every field, in a fixed order (a State change).
void writeState(Writer& w, const FlightState& s, double time) {
  for (const double v : {s.position.x, s.position.y, s.position.z, s.orientation.w, s.orientation.x, s.orientation.y,
                         s.orientation.z, s.speed, s.throttle, s.timeSinceCrash, s.velocity.x, s.velocity.y, s.velocity.z,
                         s.bodyRate.x, s.bodyRate.y, s.bodyRate.z, s.lever, s.angleOfAttack, s.heldPath, s.touchdown.runway.x,
                         s.touchdown.runway.y, s.touchdown.sinkRate, s.touchdown.bank, s.touchdown.pitch, s.touchdown.speed,
                         s.touchdown.centreline, s.touchdown.time, time}) {
    w.f64(v);
  }
  w.byte(static_cast<std::uint8_t>(s.boost | s.crashed << 1 | s.stalled << 2 | s.stallWarning << 3 | s.onGround << 4 |
                                   s.touchdown.landed << 5 | s.touchdown.onRunway << 6));
  w.byte(static_cast<std::uint8_t>(s.crashCause));
  w.varint(static_cast<std::uint64_t>(std::max(s.landings, 0)));
  w.varint(static_cast<std::uint64_t>(std::max(s.touchdowns, 0)));
}

bool readState(Reader& r, FlightState& s, double& time) {
  double* fields[] = {&s.position.x, &s.position.y, &s.position.z, &s.orientation.w, &s.orientation.x, &s.orientation.y,
                      &s.orientation.z, &s.speed, &s.throttle, &s.timeSinceCrash, &s.velocity.x, &s.velocity.y, &s.velocity.z,
                      &s.bodyRate.x, &s.bodyRate.y, &s.bodyRate.z, &s.lever, &s.angleOfAttack, &s.heldPath, &s.touchdown.runway.x,
                      &s.touchdown.runway.y, &s.touchdown.sinkRate, &s.touchdown.bank, &s.touchdown.pitch, &s.touchdown.speed,
                      &s.touchdown.centreline, &s.touchdown.time, &time};
  for (double* f : fields) {
    *f = r.f64();
    if (!std::isfinite(*f)) return false;
  }
  const std::uint8_t flags = r.byte(), cause = r.byte();
  if (flags > 127 || cause > static_cast<std::uint8_t>(CrashCause::Landing)) return false;
  s.boost = flags & 1;
  s.crashed = flags & 2;
  s.stalled = flags & 4;
  s.stallWarning = flags & 8;
  s.onGround = flags & 16;
  s.touchdown.landed = flags & 32;
  s.touchdown.onRunway = flags & 64;
  s.crashCause = static_cast<CrashCause>(cause);
  const std::uint64_t landings = r.varint(), touchdowns = r.varint();
  if (landings > 1000000 || touchdowns > 1000000) return false;
  s.landings = static_cast<int>(landings);
  s.touchdowns = static_cast<int>(touchdowns);
  return std::abs(s.position.x) <= 1e10 && std::abs(s.position.z) <= 1e10 && std::abs(s.position.y) <= 1e7;
}

}  // namespace

FlightInput quantized(const FlightInput& in) {
  FlightInput q = in;
  q.throttle = onGrid(in.throttle);
  q.yaw = onGrid(in.yaw);
  q.pitch = onGrid(in.pitch);
  q.roll = onGrid(in.roll);
  q.lever = in.lever < 0.0 || !std::isfinite(in.lever) ? -1.0 : onGrid(in.lever);
  return q;
}

void Recorder::begin(const RecordedWorld& world) {
  begun_ = true;
  world_ = world;
  body_.clear();
  input_ = FlightInput{};  // the controls before the first change: none, the lever left alone
  last_ = 0;
}

void Recorder::add(const RecordedEvent& e) {
  Writer w(body_);
  w.varint(static_cast<std::uint64_t>(std::max<std::int64_t>(e.step - last_, 0)));
  last_ = std::max(last_, e.step);
  w.byte(static_cast<std::uint8_t>(e.kind));
  switch (e.kind) {
    case RecordedEvent::Kind::Input:
      writeInputChange(w, input_, e.input);
      input_ = e.input;
      break;
    case RecordedEvent::Kind::Start:
    case RecordedEvent::Kind::Park:
      w.f64(e.position.x);
      w.f64(e.position.y);
      w.f64(e.position.z);
      w.f64(e.heading);
      if (e.kind == RecordedEvent::Kind::Start) w.byte(e.clearOfTerrain ? 1 : 0);
      break;
    case RecordedEvent::Kind::Respawn: break;
    case RecordedEvent::Kind::Model: w.byte(static_cast<std::uint8_t>(static_cast<int>(e.flight) | (e.assist ? 2 : 0))); break;
    case RecordedEvent::Kind::State: writeState(w, e.state, e.flightTime); break;
  }
}

void Recorder::input(std::int64_t step, const FlightInput& in) {
  if (in.throttle == input_.throttle && in.yaw == input_.yaw && in.pitch == input_.pitch && in.roll == input_.roll &&
      in.lever == input_.lever && in.boost == input_.boost && in.brakes == input_.brakes) {
    return;
  }
  RecordedEvent e;
  e.step = step;
  e.input = in;
  add(e);
}

std::vector<std::uint8_t> Recorder::file(std::int64_t steps) const {
  std::vector<std::uint8_t> bytes;
  Writer w(bytes);
  for (const char c : kMagic) w.byte(static_cast<std::uint8_t>(c));
  w.byte(kRecordingFormat);
  w.u32(world_.seed);
  w.byte(static_cast<std::uint8_t>(world_.terrain));
  w.byte(static_cast<std::uint8_t>(world_.erosion | world_.airfields << 1 | world_.trees << 2 | world_.assist << 3));
  w.byte(static_cast<std::uint8_t>(world_.flight));
  w.f64(world_.timeOfDay);
  bytes.insert(bytes.end(), body_.begin(), body_.end());
  w.varint(static_cast<std::uint64_t>(std::max<std::int64_t>(steps - last_, 0)));
  w.byte(0xff);  // the end
  const std::uint64_t h = fnv(kFnvStart, bytes.data(), bytes.size());
  for (int i = 0; i < 8; ++i) w.byte(static_cast<std::uint8_t>(h >> (8 * i)));
  return bytes;
}

std::vector<std::uint8_t> encodeRecording(const Recording& rec) {
  Recorder r;
  r.begin(rec.world);
  for (const RecordedEvent& e : rec.events) r.add(e);
  return r.file(rec.steps);
}

RecordingParse parseRecording(const std::uint8_t* bytes, std::size_t size) {
  RecordingParse out;
  const auto fail = [&out](std::string why) {
    out.error = std::move(why);
    out.recording = {};
    return out;
  };
  if (size < 5 || std::memcmp(bytes, kMagic, 4) != 0) return fail("not a Skyscape flight recording (it does not begin with SKYR)");
  if (bytes[4] > kRecordingFormat) {
    return fail("recorded by a newer Skyscape (format " + std::to_string(bytes[4]) + "; this one reads format " +
                std::to_string(kRecordingFormat) + ")");
  }
  if (bytes[4] != kRecordingFormat) return fail("an unknown recording format (" + std::to_string(bytes[4]) + ")");
  if (size < 5 + 8) return fail("the recording is cut short (no end)");
  std::uint64_t stored = 0;
  for (int i = 0; i < 8; ++i) stored |= static_cast<std::uint64_t>(bytes[size - 8 + i]) << (8 * i);
  if (fnv(kFnvStart, bytes, size - 8) != stored) return fail("the recording is damaged or cut short (its check does not match)");

  Reader r(bytes + 5, size - 8 - 5);
  Recording& rec = out.recording;
  rec.world.seed = r.u32();
  const std::uint8_t terrain = r.byte(), flags = r.byte(), flight = r.byte();
  if (terrain > static_cast<int>(TerrainPreset::Continents) || flight > static_cast<int>(FlightPreset::Aero) || flags > 15) {
    return fail("the recording names a world or flight model this Skyscape does not know");
  }
  rec.world.terrain = static_cast<TerrainPreset>(terrain);
  rec.world.erosion = flags & 1;
  rec.world.airfields = flags & 2;
  rec.world.trees = flags & 4;
  rec.world.assist = flags & 8;
  rec.world.flight = static_cast<FlightPreset>(flight);
  rec.world.timeOfDay = r.f64();
  if (!(rec.world.timeOfDay >= 0.0 && rec.world.timeOfDay <= 24.0)) return fail("the recording's time of day is not one");
  FlightInput input;
  std::int64_t step = 0;
  constexpr std::int64_t kMostSteps = std::int64_t{120} * 3600 * 24;  // a day of flying
  for (;;) {
    const std::uint64_t gap = r.varint();
    if (r.failed() || gap > static_cast<std::uint64_t>(kMostSteps - step)) return fail("the recording is damaged (a step out of range)");
    step += static_cast<std::int64_t>(gap);
    const std::uint8_t kind = r.byte();
    if (kind == 0xff) break;
    RecordedEvent e;
    e.step = step;
    switch (kind) {
      case static_cast<std::uint8_t>(RecordedEvent::Kind::Input):
        if (!readInputChange(r, input)) return fail("the recording is damaged (a control out of range)");
        e.input = input;
        break;
      case static_cast<std::uint8_t>(RecordedEvent::Kind::Start):
      case static_cast<std::uint8_t>(RecordedEvent::Kind::Park):
        e.position = {r.f64(), r.f64(), r.f64()};
        e.heading = r.f64();
        if (kind == static_cast<std::uint8_t>(RecordedEvent::Kind::Start)) e.clearOfTerrain = r.byte() != 0;
        if (!std::isfinite(e.position.x) || !std::isfinite(e.position.y) || !std::isfinite(e.position.z) || !std::isfinite(e.heading) ||
            std::abs(e.position.x) > 1e9 || std::abs(e.position.z) > 1e9 || std::abs(e.position.y) > 1e6) {
          return fail("the recording is damaged (a start that is no place)");
        }
        break;
      case static_cast<std::uint8_t>(RecordedEvent::Kind::Respawn): break;
      case static_cast<std::uint8_t>(RecordedEvent::Kind::Model): {
        const std::uint8_t m = r.byte();
        if (m > 3) return fail("the recording is damaged (an unknown flight model)");
        e.flight = static_cast<FlightPreset>(m & 1);
        e.assist = (m & 2) != 0;
        break;
      }
      case static_cast<std::uint8_t>(RecordedEvent::Kind::State):
        if (!readState(r, e.state, e.flightTime)) return fail("the recording is damaged (a flight state that is none)");
        break;
      default: return fail("the recording is damaged (an unknown kind of change, " + std::to_string(kind) + ")");
    }
    e.kind = static_cast<RecordedEvent::Kind>(kind);
    if (r.failed()) return fail("the recording is cut short");
    rec.events.push_back(e);
  }
  if (r.failed() || r.at() != size - 8 - 5) return fail("the recording is damaged (bytes after its end)");
  rec.steps = step;
  return out;
}

std::uint64_t stateHash(const FlightState& s) {
  std::uint64_t h = kFnvStart;
  const auto add = [&h](double v) { h = fnv(h, &v, sizeof v); };
  for (const double v : {s.position.x, s.position.y, s.position.z, s.orientation.w, s.orientation.x, s.orientation.y, s.orientation.z,
                         s.speed, s.throttle, s.timeSinceCrash, s.velocity.x, s.velocity.y, s.velocity.z, s.bodyRate.x, s.bodyRate.y,
                         s.bodyRate.z, s.lever, s.angleOfAttack, s.heldPath}) {
    add(v);
  }
  const std::uint8_t flags[] = {s.boost, s.crashed, static_cast<std::uint8_t>(s.crashCause), s.stalled, s.stallWarning, s.onGround};
  h = fnv(h, flags, sizeof flags);
  for (const int n : {s.landings, s.touchdowns}) h = fnv(h, &n, sizeof n);
  return h;
}

std::string hexHash(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace sky

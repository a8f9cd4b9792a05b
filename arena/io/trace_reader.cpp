// Reads and validates the trace format of docs/trace-format.md. Every record is checked for
// its fields' types and ranges and against what came before (a delivery needs a pickup, totals
// must match the events), so that a truncated, corrupted or hand-edited file is an error that
// names the line, never a wrong picture.
#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "arena/io/trace.hpp"
#include "common/error.hpp"

namespace forage {
namespace {

using Json = nlohmann::json;

// One line of the file, with typed, range-checked field access.
class Record {
 public:
  Record(const Json& json, const LineReader& in) : json_(json), in_(in) {}

  template <typename... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) const {
    fail("{}: line {}: {}", in_.path().string(), in_.line_number(),
         fmt::format(format, std::forward<Args>(args)...));
  }

  bool has(const char* key) const { return json_.contains(key); }

  const Json& field(const char* key) const {
    const auto it = json_.find(key);
    if (it == json_.end()) error("missing \"{}\"", key);
    return *it;
  }

  int64_t integer(const char* key, int64_t lo, int64_t hi) const {
    return checked_integer(field(key), key, lo, hi);
  }

  double number(const char* key, double lo, double hi) const {
    const Json& v = field(key);
    if (!v.is_number()) error("\"{}\": expected a number, got {}", key, v.type_name());
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi)) error("\"{}\": {} is outside [{}, {}]", key, x, lo, hi);
    return x;
  }

  std::string string(const char* key) const {
    const Json& v = field(key);
    if (!v.is_string()) error("\"{}\": expected a string, got {}", key, v.type_name());
    return v.get<std::string>();
  }

  uint64_t decimal_u64(const char* key) const {
    const std::string text = string(key);
    uint64_t v = 0;
    for (char c : text) {
      const uint64_t digit = static_cast<uint64_t>(c - '0');
      if (c < '0' || c > '9' || v > (std::numeric_limits<uint64_t>::max() - digit) / 10) {
        error("\"{}\": expected a decimal 64-bit integer, got \"{}\"", key, text);
      }
      v = v * 10 + digit;
    }
    if (text.empty()) error("\"{}\": expected a decimal 64-bit integer, got \"\"", key);
    return v;
  }

  // An array of integers in [lo, hi]; `size` < 0 accepts any length.
  template <typename T>
  std::vector<T> integers(const char* key, int64_t lo, int64_t hi, int64_t size) const {
    const Json& v = field(key);
    if (!v.is_array()) error("\"{}\": expected an array, got {}", key, v.type_name());
    if (size >= 0 && static_cast<int64_t>(v.size()) != size) {
      error("\"{}\": expected {} values, got {}", key, size, v.size());
    }
    std::vector<T> out;
    out.reserve(v.size());
    for (const Json& x : v) out.push_back(static_cast<T>(checked_integer(x, key, lo, hi)));
    return out;
  }

 private:
  int64_t checked_integer(const Json& v, const char* key, int64_t lo, int64_t hi) const {
    if (!v.is_number_integer()) error("\"{}\": expected an integer, got {}", key, v.type_name());
    if (v.is_number_unsigned() && v.get<uint64_t>() > static_cast<uint64_t>(hi)) {
      error("\"{}\": {} is outside [{}, {}]", key, v.get<uint64_t>(), lo, hi);
    }
    const int64_t x = v.get<int64_t>();
    if (x < lo || x > hi) error("\"{}\": {} is outside [{}, {}]", key, x, lo, hi);
    return x;
  }

  const Json& json_;
  const LineReader& in_;
};

constexpr int64_t kMaxTick = int64_t{1} << 40;
constexpr int32_t kMaxMrad = 3142;  // pi, rounded up

// Reads the records after the header, keeping the state the checks need.
class TraceParser {
 public:
  TraceParser(LineReader& in, Trace& trace) : in_(in), t_(trace) {}

  void header(const Record& r) {
    if (!r.has("format") || !r.field("format").is_string() ||
        r.string("format") != "forage-trace") {
      r.error("not a forage trace (expected \"format\": \"forage-trace\" in the first line)");
    }
    const int64_t version = r.integer("version", 0, std::numeric_limits<int32_t>::max());
    if (version != kTraceVersion) {
      r.error("trace format version {} is not supported (this forage reads version {})", version,
              kTraceVersion);
    }
    TraceHeader& h = t_.header;
    h.algorithm = r.string("algorithm");
    h.distribution = r.string("distribution");
    h.physics = r.string("physics");
    h.robots = static_cast<int>(r.integer("robots", 1, 1'000'000));
    h.trial_seed = r.decimal_u64("trial_seed");
    h.ticks_per_second = static_cast<int>(r.integer("ticks_per_second", 1, 100'000));
    h.sample_every = static_cast<int>(r.integer("sample_every", 1, 1'000'000));
    h.duration_s = r.number("duration_s", 0.0, 1e9);
    h.arena_half_m = r.number("arena_half_m", 1e-3, 1e6);
    const Json& nest = r.field("nest");
    if (!nest.is_object()) r.error("\"nest\": expected an object, got {}", nest.type_name());
    h.nest_radius_m = Record(nest, in_).number("radius_m", 0.0, h.arena_half_m);
    h.light_height_m = r.number("light_height_m", 0.0, 1e6);
    h.robot_radius_m = r.number("robot_radius_m", 1e-6, h.arena_half_m);
    h.seed_radius_m = r.number("seed_radius_m", 0.0, h.arena_half_m);
    h.pickup_radius_m = r.number("pickup_radius_m", 0.0, h.arena_half_m);
    h.pheromone_decay_per_s = r.number("pheromone_decay_per_s", 0.0, 1e9);
    h.pheromone_min_weight = r.number("pheromone_min_weight", 0.0, 1.0);
    bound_mm_ = static_cast<int32_t>(std::ceil(h.arena_half_m * 1000.0)) + 1;
    h.seeds_mm = r.integers<int32_t>("seeds", -bound_mm_, bound_mm_, -1);
    if (h.seeds_mm.size() % 2 != 0) r.error("\"seeds\": expected x, y pairs, got an odd count");
    seed_state_.assign(h.seeds_mm.size() / 2, 0);
    carrying_.assign(h.robots, -1);
  }

  void record(const Record& r) {
    if (ended_) r.error("a record after the \"end\" record");
    const std::string type = r.string("type");
    if (type == "state") return state(r);  // a declaration, outside the clock
    const int64_t tick = r.integer("tick", 0, kMaxTick);
    if (tick < tick_) r.error("tick {} comes after tick {}", tick, tick_);
    tick_ = tick;
    if (type == "sample") {
      sample(r, tick);
    } else if (type == "pickup" || type == "delivery") {
      seed_event(r, tick, type == "delivery");
    } else if (type == "laid") {
      laid(r, tick);
    } else if (type == "expired") {
      expired(r, tick);
    } else if (type == "second") {
      second(r, tick);
    } else if (type == "end") {
      end(r, tick);
    } else {
      r.error("unknown record type \"{}\"", type);
    }
  }

  void finish() const {
    if (!ended_) {
      fail("{}: truncated after line {}: no \"end\" record (the run did not finish?)",
           in_.path().string(), in_.line_number());
    }
  }

 private:
  void state(const Record& r) {
    const int64_t index = r.integer("index", 0, 1'000'000);
    if (index != static_cast<int64_t>(t_.states.size())) {
      r.error("state index {} out of order (expected {})", index, t_.states.size());
    }
    t_.states.push_back(r.string("name"));
  }

  void sample(const Record& r, int64_t tick) {
    const int n = t_.header.robots;
    if (!t_.samples.empty() && tick == t_.samples.back().tick)
      r.error("a second sample at tick {}", tick);
    TraceSample s;
    s.tick = tick;
    s.pose = r.integers<int32_t>("pose", -bound_mm_, bound_mm_, 3 * n);
    for (int k = 0; k < n; ++k) {
      if (std::abs(s.pose[3 * k + 2]) > kMaxMrad) {
        r.error("\"pose\": robot {} heading {} mrad is outside [-{}, {}]", k, s.pose[3 * k + 2],
                kMaxMrad, kMaxMrad);
      }
    }
    if (r.has("carrying")) {
      s.carrying = r.integers<uint8_t>("carrying", 0, 1, n);
    } else if (t_.samples.empty()) {
      r.error("missing \"carrying\" (required in the first sample)");
    } else {
      s.carrying = t_.samples.back().carrying;
    }
    if (r.has("state")) {
      s.state = r.integers<int>("state", 0, static_cast<int64_t>(t_.states.size()) - 1, n);
    } else if (!t_.samples.empty()) {
      s.state = t_.samples.back().state;
    }
    for (int k = 0; k < n; ++k) {
      if ((s.carrying[k] != 0) != (carrying_[k] >= 0)) {
        r.error("robot {} carrying flag {} disagrees with the pickup and delivery records", k,
                s.carrying[k]);
      }
    }
    t_.samples.push_back(std::move(s));
  }

  void seed_event(const Record& r, int64_t tick, bool delivery) {
    const int robot = static_cast<int>(r.integer("robot", 0, t_.header.robots - 1));
    const int seed =
        static_cast<int>(r.integer("seed", 0, static_cast<int64_t>(seed_state_.size()) - 1));
    if (delivery) {
      if (carrying_[robot] != seed)
        r.error("robot {} delivers seed {} it does not carry", robot, seed);
      carrying_[robot] = -1;
      seed_state_[seed] = 2;
      ++deliveries_;
    } else {
      if (carrying_[robot] >= 0)
        r.error("robot {} picks up seed {} while carrying one", robot, seed);
      if (seed_state_[seed] != 0) r.error("seed {} is picked up but is not on the ground", seed);
      carrying_[robot] = seed;
      seed_state_[seed] = 1;
      ++pickups_;
    }
    t_.seed_events.push_back({tick, robot, seed, delivery});
  }

  void laid(const Record& r, int64_t tick) {
    const int64_t first = r.integer("first_serial", 0, kMaxTick * 1'000'000);
    const int64_t birth = r.integer("birth_tick", 0, tick);
    if (first < laid_end_) r.error("pheromone serial {} was already laid", first);
    const auto xy = r.integers<int32_t>("xy", -bound_mm_, bound_mm_, -1);
    if (xy.empty() || xy.size() % 2 != 0) r.error("\"xy\": expected one or more x, y pairs");
    for (std::size_t k = 0; k < xy.size(); k += 2) {
      t_.pheromones.push_back({first + static_cast<int64_t>(k / 2), birth, xy[k], xy[k + 1], -1});
    }
    laid_end_ = first + static_cast<int64_t>(xy.size() / 2);
  }

  void expired(const Record& r, int64_t tick) {
    const int64_t first = r.integer("first_serial", 0, kMaxTick * 1'000'000);
    const int64_t count = r.integer("count", 1, kMaxTick * 1'000'000);
    // Markers expire in the order they were laid (they share one decay rate).
    if (first != expired_end_)
      r.error("expired serials start at {}, expected {}", first, expired_end_);
    if (first + count > laid_end_)
      r.error("serials up to {} expire but were never laid", first + count - 1);
    expired_end_ = first + count;
    // Serials skipped by "laid" lived under a tick and have no entry.
    while (next_to_expire_ < t_.pheromones.size() &&
           t_.pheromones[next_to_expire_].serial < expired_end_) {
      t_.pheromones[next_to_expire_++].expired_tick = tick;
    }
  }

  void second(const Record& r, int64_t tick) {
    TraceSecond s;
    s.tick = tick;
    s.pickups = static_cast<int>(r.integer("pickups", 0, std::numeric_limits<int32_t>::max()));
    s.deliveries = static_cast<int>(r.integer("deliveries", 0, s.pickups));
    s.carried = static_cast<int>(r.integer("carried", 0, t_.header.robots));
    s.pheromones = r.integer("pheromones", 0, kMaxTick * 1'000'000);
    s.fitness = r.number("fitness", 0.0, 1e18);
    if (s.pickups != pickups_ || s.deliveries != deliveries_ ||
        s.carried != pickups_ - deliveries_) {
      r.error(
          "totals (pickups {}, deliveries {}, carried {}) disagree with the events before them "
          "({}, {}, {})",
          s.pickups, s.deliveries, s.carried, pickups_, deliveries_, pickups_ - deliveries_);
    }
    t_.seconds.push_back(s);
  }

  void end(const Record& r, int64_t tick) {
    const Json& j = r.field("result");
    if (!j.is_object()) r.error("\"result\": expected an object, got {}", j.type_name());
    const Record res(j, in_);
    TrialResult& out = t_.result;
    out.seed = res.decimal_u64("seed");
    out.robots = static_cast<int>(res.integer("robots", 0, 1'000'000));
    out.seeds_total = static_cast<int>(res.integer("seeds_total", 0, 1'000'000'000));
    out.pickups = static_cast<int>(res.integer("pickups", 0, 1'000'000'000));
    out.deliveries = static_cast<int>(res.integer("deliveries", 0, out.pickups));
    out.carried_at_end = static_cast<int>(res.integer("carried_at_end", 0, out.robots));
    out.fitness = res.number("fitness", 0.0, 1e18);
    out.percent_collected = res.number("percent_collected", 0.0, 100.0);
    out.fitness_percent = res.number("fitness_percent", 0.0, 100.0);
    out.ticks = res.integer("ticks", 0, kMaxTick);
    out.last_delivery_tick = res.integer("last_delivery_tick", -1, kMaxTick);
    if (out.robots != t_.header.robots || out.seeds_total != static_cast<int>(seed_state_.size()) ||
        out.ticks != tick || out.pickups != pickups_ || out.deliveries != deliveries_ ||
        out.carried_at_end != pickups_ - deliveries_ || out.seed != t_.header.trial_seed) {
      r.error("the result disagrees with the header and the records before it");
    }
    if (t_.samples.empty() || t_.samples.back().tick != tick) r.error("no sample at the last tick");
    ended_ = true;
  }

  LineReader& in_;
  Trace& t_;
  int32_t bound_mm_ = 0;
  int64_t tick_ = 0;
  bool ended_ = false;
  std::vector<uint8_t> seed_state_;  // 0 ground, 1 carried, 2 delivered
  std::vector<int> carrying_;        // seed carried by each robot, -1 if none
  int pickups_ = 0;
  int deliveries_ = 0;
  int64_t laid_end_ = 0;
  int64_t expired_end_ = 0;
  std::size_t next_to_expire_ = 0;
};

Json parse_line(const std::string& line, const LineReader& in) {
  Json j = Json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    fail("{}: line {}: not JSON{}", in.path().string(), in.line_number(),
         in.line_number() == 1 ? " (not a forage trace?)" : "");
  }
  if (!j.is_object()) {
    fail("{}: line {}: expected a JSON object, got {}", in.path().string(), in.line_number(),
         j.type_name());
  }
  return j;
}

}  // namespace

Trace read_trace(const std::filesystem::path& path) {
  Trace trace;
  LineReader in(path);
  TraceParser parser(in, trace);
  std::string line;
  if (!in.next(line)) fail("{}: empty file (not a forage trace)", path.string());
  parser.header(Record(parse_line(line, in), in));
  while (in.next(line)) {
    const Json j = parse_line(line, in);
    parser.record(Record(j, in));
  }
  parser.finish();
  return trace;
}

}  // namespace forage

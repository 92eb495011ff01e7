#include "simulator/vn_diagram.h"

#include <cmath>
#include <cstddef>
#include <utility>

#include "core/units.h"
#include "simulator/batch.h"

namespace tailsim::simulator {
namespace {

namespace rb = rigid_body;
constexpr double kG = units::kStandardGravity;

struct Sample {
  double q = 0.0;
  TrimResult trim;
};

/// The point's trims: the 1-g trim, the downward scan (lazily extended and shared by both
/// limits), and the roots.
class Scan {
 public:
  Scan(const AeroDatabase& db, const VnCondition& c, const VnOptions& o)
      : db_(db), condition_(c), options_(o) {
    setup_.flap = c.flap;
    setup_.ice = o.ice;
    setup_.mass = o.mass;
    setup_.circuit = o.circuit;
  }

  Sample at(double q) {
    TrimRequest r;
    r.airspeed = condition_.calibrated_airspeed;
    r.calibrated = true;
    r.altitude = options_.altitude;
    r.thrust_coefficient = condition_.thrust_coefficient;
    r.pitch_rate = q;
    r.ct_max = options_.ct_max;
    ++trims_;
    return {q, trim(db_, setup_, r)};
  }

  /// Scan sample k (k = 0 is the 1-g trim); nullptr past the first failed trim.
  const Sample* sample(std::size_t k) {
    while (samples_.size() <= k && !failed_) {
      const double q = -static_cast<double>(samples_.size()) * step_;
      Sample s = at(q);
      if (!s.trim.trimmed()) {
        failed_ = true;
        failure_ = std::move(s);
        break;
      }
      samples_.push_back(std::move(s));
    }
    return k < samples_.size() ? &samples_[k] : nullptr;
  }

  /// Starts the scan at the 1-g trim s0 (q = 0) with steps of `step` rad/s.
  void start(Sample s0, double step) {
    samples_.assign(1, std::move(s0));
    step_ = step;
  }
  bool failed() const { return failed_; }
  const Sample& failure() const { return failure_; }

  /// The last trimmed sample before the failure at q_fail, bisected to the tolerance (once).
  const Sample& boundary() {
    if (!boundary_) {
      Sample good = samples_.back();
      double bad = failure_.q;
      while (std::abs(good.q - bad) > options_.boundary_tolerance) {
        Sample mid = at(0.5 * (good.q + bad));
        if (mid.trim.trimmed()) {
          good = std::move(mid);
        } else {
          bad = mid.q;
          failure_ = std::move(mid);
        }
      }
      boundary_ = std::move(good);
    }
    return *boundary_;
  }

  int trims() const { return trims_; }
  const VnOptions& options() const { return options_; }

 private:
  const AeroDatabase& db_;
  VnCondition condition_;
  VnOptions options_;
  AircraftSetup setup_;
  double step_ = 0.0;
  std::vector<Sample> samples_;
  bool failed_ = false;
  Sample failure_;
  std::optional<Sample> boundary_;
  int trims_ = 0;
};

VnStatus failure_status(TrimStatus s) {
  switch (s) {
    case TrimStatus::elevator_limit: return VnStatus::elevator_limit;
    case TrimStatus::clmax_exceeded: return VnStatus::clmax_exceeded;
    default: return VnStatus::no_convergence;
  }
}

VnLimitPoint limit_point(VnStatus status, const Sample& s, const AlphaTailLimit& limit) {
  const TrimResult& t = s.trim;
  VnLimitPoint p;
  p.status = status;
  p.pitch_rate = s.q;
  // du/dt = dw/dt = 0 with p = r = v = 0: X/m = q w + g sin(theta), Z/m = -q u - g cos(theta).
  p.nz = std::cos(t.body[rb::kTheta]) + s.q * t.body[rb::kU] / kG;
  p.load_factor = std::cos(t.flight_path_angle) + s.q * t.true_airspeed / kG;
  p.alpha = t.alpha;
  p.alpha_tail = t.alpha_tail;
  p.elevator = t.elevator;
  p.flight_path_angle = t.flight_path_angle;
  p.limit_alpha_tail = limit(t.elevator);
  return p;
}

/// Illinois root of g(q) = alpha_t - limit(de) between a (g > 0) and b (g <= 0).
VnLimitPoint refine(Scan& scan, Sample a, Sample b, const AlphaTailLimit& limit) {
  const auto g = [&](const Sample& s) { return s.trim.alpha_tail - limit(s.trim.elevator); };
  double fa = g(a), fb = g(b);
  int side = 0;
  for (int it = 0;
       it < 200 && std::abs(a.q - b.q) > scan.options().pitch_rate_tolerance && fb != 0.0; ++it) {
    double c = (a.q * fb - b.q * fa) / (fb - fa);
    if (!(c < std::max(a.q, b.q) && c > std::min(a.q, b.q))) c = 0.5 * (a.q + b.q);
    Sample s = scan.at(c);
    if (!s.trim.trimmed()) return limit_point(failure_status(s.trim.status), a, limit);
    const double fc = g(s);
    if (fc > 0.0) {
      a = std::move(s);
      fa = fc;
      if (side == 1) fb *= 0.5;
      side = 1;
    } else {
      b = std::move(s);
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    }
  }
  return limit_point(VnStatus::reached, std::abs(g(a)) < std::abs(g(b)) ? a : b, limit);
}

VnLimitPoint find_limit(Scan& scan, const AlphaTailLimit& limit) {
  const auto g = [&](const Sample& s) { return s.trim.alpha_tail - limit(s.trim.elevator); };
  const Sample& s0 = *scan.sample(0);
  if (g(s0) <= 0.0) return limit_point(VnStatus::at_trim, s0, limit);
  for (std::size_t k = 1;; ++k) {
    const Sample* s = scan.sample(k);
    const Sample previous = *scan.sample(k - 1);
    if (s == nullptr) {  // a trim failed between q_k-1 and q_k
      const Sample edge = scan.boundary();
      if (g(edge) <= 0.0) return refine(scan, previous, edge, limit);
      return limit_point(failure_status(scan.failure().trim.status), edge, limit);
    }
    if (g(*s) <= 0.0) return refine(scan, previous, *s, limit);
    const VnLimitPoint here = limit_point(VnStatus::not_reached, *s, limit);
    if (here.load_factor < scan.options().min_load_factor) return here;
  }
}

}  // namespace

const char* to_string(VnStatus status) {
  switch (status) {
    case VnStatus::reached: return "reached";
    case VnStatus::at_trim: return "at_trim";
    case VnStatus::elevator_limit: return "elevator_limit";
    case VnStatus::clmax_exceeded: return "clmax_exceeded";
    case VnStatus::no_convergence: return "no_convergence";
    case VnStatus::not_reached: return "not_reached";
    case VnStatus::no_trim: return "no_trim";
  }
  return "unknown";
}

VnPoint vn_point(const AeroDatabase& db, const VnCondition& condition, const VnOptions& options,
                 const AlphaTailLimit& stall_limit, const AlphaTailLimit& break_limit) {
  Scan scan(db, condition, options);
  VnPoint p;
  p.condition = condition;
  const Sample s0 = scan.at(0.0);
  p.trim_status = s0.trim.status;
  p.true_airspeed = s0.trim.true_airspeed;
  if (!s0.trim.trimmed()) {
    p.trims = scan.trims();
    return p;
  }
  p.trim_alpha_tail = s0.trim.alpha_tail;
  p.trim_elevator = s0.trim.elevator;
  p.trim_thrust_coefficient = s0.trim.thrust_coefficient;
  scan.start(s0, options.load_factor_step * kG / s0.trim.true_airspeed);
  p.stall = find_limit(scan, stall_limit);
  p.hinge_break = find_limit(scan, break_limit);
  p.trims = scan.trims();
  return p;
}

VnPoint vn_point(const AeroDatabase& db, const VnCondition& condition, const VnOptions& options) {
  const TailTables& tail = db.tail(options.ice);
  const TailLimitOptions lo = options.limits;
  return vn_point(
      db, condition, options,
      [&tail, lo](double de) { return tail_stall_angle(tail, de, lo).alpha_tail; },
      [&tail, lo](double de) { return hinge_break_angle(tail, de, lo).alpha_tail; });
}

std::vector<VnPoint> vn_diagram(const AeroDatabase& db, const VnGrid& grid,
                                const VnOptions& options, unsigned threads) {
  std::vector<VnCondition> conditions;
  for (double f : grid.flaps)
    for (double ct : grid.thrust_coefficients)
      for (double v : grid.calibrated_airspeeds)
        conditions.push_back({.flap = f, .thrust_coefficient = ct, .calibrated_airspeed = v});
  return parallel_map(
      conditions.size(), [&](std::size_t i) { return vn_point(db, conditions[i], options); },
      threads);
}

}  // namespace tailsim::simulator

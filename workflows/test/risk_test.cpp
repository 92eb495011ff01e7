// The Monte Carlo risk pieces against independent values: the Wilson interval and
// Spearman's correlation by hand, the counter-based draws' independence of the order they
// are made in and their moments, and the realised tables against the changes the
// uncertainty model documents.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "simulator/tail_limits.h"
#include "synthetic/reference_twin_otter.h"
#include "workflows/binomial_interval.h"
#include "workflows/database_realisation.h"
#include "workflows/rank_correlation.h"
#include "workflows/risk_analysis.h"
#include "workflows/sample_random.h"
#include "workflows/uncertainty_model.h"

using namespace tailsim;
using namespace tailsim::workflows;

TEST_CASE("wilson_interval matches the formula worked by hand", "[risk]") {
  // 0 of 20: [0, z^2/(n + z^2)] = [0, 3.8415/23.8415].
  const ProportionInterval none = wilson_interval(0, 20);
  CHECK(none.lower == 0.0);
  CHECK(none.upper == Approx(3.841458820694124 / 23.841458820694124).epsilon(1e-12));
  const ProportionInterval half = wilson_interval(5, 10);  // symmetric about 0.5
  CHECK(half.lower == Approx(0.236593090512564).epsilon(1e-12));
  CHECK(half.upper == Approx(0.7634069094874361).epsilon(1e-12));
  CHECK(wilson_interval(20, 20).upper == 1.0);
  CHECK(wilson_interval(0, 0).upper == 1.0);
}

TEST_CASE("rank_correlation: monotone series, ties by mean rank, constant series", "[risk]") {
  const std::vector<double> a{1, 2, 3, 4, 5}, up{10, 20, 35, 80, 81}, down{5, 4, 3, 2, -7};
  CHECK(*rank_correlation(a, up) == Approx(1.0));
  CHECK(*rank_correlation(a, down) == Approx(-1.0));
  // ranks [1, 2.5, 2.5, 4] and [1, 3, 2, 4]: 4.5 / sqrt(4.5 * 5).
  const std::vector<double> t{1, 2, 2, 3}, u{1, 3, 2, 4};
  CHECK(*rank_correlation(t, u) == Approx(4.5 / std::sqrt(22.5)).epsilon(1e-12));
  const std::vector<double> flat{2, 2, 2, 2};
  CHECK_FALSE(rank_correlation(t, flat).has_value());
}

TEST_CASE("SampleRandom: sample i's numbers depend on (seed, i) only", "[risk]") {
  SampleRandom a(7, 3), b(7, 3), c(7, 4), d(8, 3);
  const std::uint64_t first = a.next();
  CHECK(first == b.next());
  CHECK(first != c.next());
  CHECK(first != d.next());
  // Moments of the normals: mean 0 and variance 1 within 4 standard errors of 20,000.
  SampleRandom r(1, 0);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
  }
  CHECK(std::abs(sum / n) < 4.0 / std::sqrt(n));
  CHECK(std::abs(sum2 / n - 1.0) < 4.0 * std::sqrt(2.0 / n));
}

TEST_CASE("draw_inputs keeps the model's spreads, bounds and correlations", "[risk]") {
  const UncertaintyModel m = default_uncertainty_model();
  const auto l = correlation_factor(m);
  const auto idx = [](UncertainInput i) { return static_cast<std::size_t>(i); };
  const std::size_t n = 4000;
  std::vector<double> off, slope, weight;
  for (std::size_t i = 0; i < n; ++i) {
    const InputValues x = draw_inputs(m, l, 11, i);
    off.push_back(x[idx(UncertainInput::cm_wb_offset)]);
    slope.push_back(x[idx(UncertainInput::cm_wb_alpha_slope)]);
    weight.push_back(x[idx(UncertainInput::weight_scale)]);
  }
  double so = 0, ss = 0, sos = 0, wmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    so += off[i] * off[i];
    ss += slope[i] * slope[i];
    sos += off[i] * slope[i];
    wmax = std::max(wmax, std::abs(weight[i]));
  }
  // Tolerances: the sample sigma's relative standard error is 1/sqrt(2n) = 1.1 %, the
  // sample correlation's (1 - r^2)/sqrt(n) = 0.010: 5 % and 0.05 are 4.5 and 5 of them.
  CHECK(std::sqrt(so / n) == Approx(0.005).epsilon(0.05));
  CHECK(std::sqrt(ss / n) == Approx(0.03).epsilon(0.05));
  CHECK(sos / std::sqrt(so * ss) == Approx(-0.6).margin(0.05));
  CHECK(wmax <= 0.05);  // uniform within its half-width
  CHECK(wmax > 0.049);  // all 4000 inside +-0.98 h has probability 0.98^4000 ~ 1e-35
  // Drawing sample 17 alone gives what it gave among the others.
  CHECK(draw_inputs(m, l, 11, 17)[idx(UncertainInput::cm_wb_offset)] == off[17]);
}

TEST_CASE("realised_database: zero inputs give the nominal tables, each input its change",
          "[risk]") {
  const AeroDatabase db = synthetic::reference_twin_otter();
  const AeroDatabase same = realised_database(db, InputValues{});
  CHECK(same.wing_body().cm.values() == db.wing_body().cm.values());
  CHECK(same.tail(IceState::iced).lift.grid() == db.tail(IceState::iced).lift.grid());
  CHECK(same.tail_geometry().arm == db.tail_geometry().arm);

  InputValues x{};
  const double shift = 1.5 * 0.017453292519943295;  // stall 1.5 deg earlier (less negative)
  x[static_cast<std::size_t>(UncertainInput::tail_stall_shift_iced)] = shift;
  x[static_cast<std::size_t>(UncertainInput::cg_shift)] = 0.04;
  x[static_cast<std::size_t>(UncertainInput::cz_wb_scale)] = 0.1;
  const AeroDatabase r = realised_database(db, x);
  const double stall = simulator::tail_stall_angle(db.tail(IceState::iced), 0.0).alpha_tail;
  CHECK(simulator::tail_stall_angle(r.tail(IceState::iced), 0.0).alpha_tail ==
        Approx(stall + shift).epsilon(1e-12));
  CHECK(simulator::tail_stall_angle(r.tail(IceState::clean), 0.0).alpha_tail ==
        simulator::tail_stall_angle(db.tail(IceState::clean), 0.0).alpha_tail);
  CHECK(r.shared_grids().tail_iced == db.shared_grids().tail_iced);
  // c.g. 4 % cbar aft: Cm_wb - 0.04 CZ_wb (the nominal CZ), arm 0.04 cbar shorter.
  const std::size_t k = db.wing_body().cm.values().size() / 2;
  CHECK(r.wing_body().cm.values()[k] ==
        Approx(db.wing_body().cm.values()[k] - 0.04 * db.wing_body().cz.values()[k]));
  CHECK(r.wing_body().cz.values()[k] == Approx(1.1 * db.wing_body().cz.values()[k]));
  CHECK(r.tail_geometry().arm ==
        Approx(db.tail_geometry().arm - 0.04 * db.wing().chord).epsilon(1e-12));
}

TEST_CASE("pack and unpack round-trip a sample exactly", "[risk]") {
  SampleOutcome o;
  o.inputs[3] = 0.1234567890123;
  o.points.push_back({true, true, false, true, false, -0.0123, true, true});
  o.points.push_back({false, false, false, false, false, 0.0});
  std::vector<double> v;
  pack(o, v);
  REQUIRE(v.size() == packed_size(2));
  const SampleOutcome back = unpack(v, 2);
  CHECK(back.inputs == o.inputs);
  CHECK(back.points[0].tail_stall);
  CHECK_FALSE(back.points[0].hinge_break);
  CHECK(back.points[0].stall_margin == -0.0123);
  CHECK_FALSE(back.points[1].assessed);
  CHECK(back.points[0].vn_tail_stall);
  CHECK_FALSE(back.points[1].vn_assessed);
}

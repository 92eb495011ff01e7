#include "estimation/regressor_pool.h"

#include "core/input_error.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace tailsim;
using namespace tailsim::estimation;
using flight_data::Channel;
using flight_data::Maneuver;

namespace {

Channel make_channel(const std::string& name, const std::string& unit, std::vector<double> si) {
  return Channel{name, units::parse(unit), std::move(si)};
}

// Four samples with hand-checkable values (SI).
Maneuver small_maneuver(bool with_phat, double offset = 0.0) {
  flight_data::Metadata md;
  md.source_file = "synthetic.csv";
  md.maneuver_id = "synthetic";
  md.reference_geometry = flight_data::ReferenceGeometry{39.0, 20.0, 2.0};
  md.configuration.flap_rad = 0.1;
  std::vector<Channel> channels = {make_channel("t", "s", {0.0, 0.02, 0.04, 0.06}),
                                   make_channel("V", "m/s", {50.0, 50.0, 100.0, 100.0}),
                                   make_channel("alpha", "rad", {0.0 + offset, 0.05, 0.1, 0.2}),
                                   make_channel("beta", "rad", {0.01, -0.02, 0.03, 0.0}),
                                   make_channel("p", "rad/s", {0.5, -0.5, 1.0, 0.0}),
                                   make_channel("q", "rad/s", {0.1, 0.2, 0.3, 0.4}),
                                   make_channel("r", "rad/s", {0.0, 0.1, 0.0, -0.1}),
                                   make_channel("Cn", "1", {1.0, 2.0, 3.0, 4.0})};
  if (with_phat) channels.push_back(make_channel("phat", "1", {9.0, 9.0, 9.0, 9.0}));
  return Maneuver(md, channels);
}

}  // namespace

TEST_CASE("term names parse into factors") {
  CHECK(parse_term("bias").factors.empty());
  const auto product = parse_term("alpha * beta");
  CHECK(product.name == "alpha*beta");
  REQUIRE(product.factors.size() == 2);
  CHECK(product.factors[1].variable == "beta");
  const auto square = parse_term("alpha^2");
  REQUIRE(square.factors.size() == 1);
  CHECK(square.factors[0].power == 2);
  const auto spline = parse_term("(alpha-5deg)+");
  REQUIRE(spline.factors[0].knot);
  // 5° in rad, exact to rounding of the product 5·π/180.
  CHECK(*spline.factors[0].knot == Approx(5.0 * std::numbers::pi / 180.0).epsilon(1e-15));
  CHECK(*parse_term("(alpha+0.02)+").factors[0].knot == Approx(-0.02).epsilon(1e-15));
  for (const char* bad : {"gamma", "alpha^1", "alpha^x", "(alpha-5deg)", "(alpha-x)+", "",
                          "alpha**beta", "(-5deg)+"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_term(bad), InputError);
  }
}

TEST_CASE("regressor columns are the listed functions of the channels") {
  const std::vector<Maneuver> maneuvers = {small_maneuver(false)};
  const auto m = build_regressors(maneuvers, {"bias", "alpha", "alpha^2", "alpha*beta",
                                              "(alpha-0.07)+", "phat", "qhat", "rhat", "flap"});
  REQUIRE(m.columns.rows() == 4);
  REQUIRE(m.segments == std::vector<Eigen::Index>{4});
  const Eigen::Matrix<double, 4, 9> expected =
      (Eigen::Matrix<double, 9, 4>() << 1, 1, 1, 1, 0.0, 0.05, 0.1, 0.2, 0.0, 0.0025, 0.01, 0.04,
       0.0, -0.001, 0.003, 0.0, 0.0, 0.0, 0.03, 0.13, 0.5 * 20 / 100, -0.5 * 20 / 100,
       1.0 * 20 / 200, 0.0,                                         // p b / 2V
       0.1 * 2 / 100, 0.2 * 2 / 100, 0.3 * 2 / 200, 0.4 * 2 / 200,  // q cbar / 2V
       0.0, 0.1 * 20 / 100, 0.0, -0.1 * 20 / 200, 0.1, 0.1, 0.1, 0.1)
          .finished()
          .transpose();
  // Hand values: exact up to a few rounding units.
  CHECK((m.columns - expected).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("a record's own phat channel is used, and records stack as segments") {
  const std::vector<Maneuver> maneuvers = {small_maneuver(true), small_maneuver(false, 0.3)};
  const auto m = build_regressors(maneuvers, {"phat", "alpha"});
  CHECK(m.segments == std::vector<Eigen::Index>{4, 4});
  CHECK(m.columns(0, 0) == 9.0);
  CHECK(m.columns(4, 0) == Approx(0.1).epsilon(1e-15));
  CHECK(m.columns(4, 1) == 0.3);
  const auto z = stack_response(maneuvers, "Cn");
  CHECK(z.size() == 8);
  CHECK(z[7] == 4.0);
}

TEST_CASE("missing channels and geometry are input errors naming them") {
  const std::vector<Maneuver> maneuvers = {small_maneuver(false)};
  CHECK_THROWS_WITH(build_regressors(maneuvers, {"elevator"}), Catch::Contains("elevator"));
  CHECK_THROWS_WITH(stack_response(maneuvers, "Cm"), Catch::Contains("Cm"));
  CHECK_THROWS_AS(build_regressors(maneuvers, {"alpha", "alpha"}), InputError);

  auto md = maneuvers[0].metadata();
  md.reference_geometry.reset();
  const std::vector<Maneuver> bare = {Maneuver(md, maneuvers[0].channels())};
  CHECK_THROWS_WITH(build_regressors(bare, {"rhat"}), Catch::Contains("geometry"));
  PoolOptions options;
  options.geometry = flight_data::ReferenceGeometry{1.0, 10.0, 1.0};
  CHECK(build_regressors(bare, {"rhat"}, options).columns(1, 0) ==
        Approx(0.1 * 10 / 100).epsilon(1e-15));
}

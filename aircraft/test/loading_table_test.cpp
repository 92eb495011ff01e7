#include "simulator/loading_table.h"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "core/units.h"

using namespace tailsim;
using simulator::LoadingTable;

// Two loadings 1,000 lb apart: the inertias are linear in weight between them (a hand
// calculation at a quarter of the way), held outside, and the mass is the weight in kg.
TEST_CASE("loading table interpolates between loadings and holds outside") {
  const LoadingTable t{{{1000.0, 100.0, 200.0, 300.0, 10.0}, {2000.0, 140.0, 260.0, 340.0, 30.0}}};
  const auto q = t.at(1250.0);
  CHECK(q.mass == 1250.0 * units::kPoundMass);
  CHECK(q.ixx == Approx(110.0).epsilon(1e-15));
  CHECK(q.iyy == Approx(215.0).epsilon(1e-15));
  CHECK(q.izz == Approx(310.0).epsilon(1e-15));
  CHECK(q.ixz == Approx(15.0).epsilon(1e-15));
  CHECK(t.at(500.0).iyy == 200.0);
  CHECK(t.at(500.0).mass == 500.0 * units::kPoundMass);
  CHECK(t.at(3000.0).iyy == 260.0);
  CHECK(t.at(2000.0).ixz == 30.0);  // a listed loading exactly
  CHECK_THROWS_AS(t.at(0.0), std::invalid_argument);
  CHECK_THROWS_AS(t.at(std::nan("")), std::invalid_argument);
}

TEST_CASE("one loading holds its inertias at every weight") {
  const LoadingTable t{{{1500.0, 1285.0, 1825.0, 2667.0, 0.0}}};
  CHECK(t.at(1000.0).iyy == 1825.0);
  CHECK(t.at(1800.0).izz == 2667.0);
}

TEST_CASE("an invalid loading table names the broken rule") {
  std::string why;
  CHECK_FALSE(LoadingTable{}.is_valid(&why));
  CHECK(why.find("empty") != std::string::npos);
  const LoadingTable descending{{{2000.0, 1, 1, 1, 0}, {1000.0, 1, 1, 1, 0}}};
  CHECK_FALSE(descending.is_valid(&why));
  CHECK(why.find("ascending") != std::string::npos);
  const LoadingTable indefinite{{{1000.0, 1.0, 1.0, 1.0, 2.0}}};  // Ixx Izz < Ixz^2
  CHECK_FALSE(indefinite.is_valid(&why));
  CHECK(why.find("Ixz") != std::string::npos);
}

// A maneuver record as a replay (app/maneuver_replay.h, app/replay_start_window.h), against
// independent references: the analytic two-state short period for the record's inertia,
// injected trim biases recovered by the start window, the day's density, and the c.g.
// transfer in the build-up against the cross product by hand.
#include "workflows/maneuver_replay.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/atmosphere.h"
#include "core/units.h"
#include "flight_data/read_maneuver.h"
#include "simulator/aero_buildup.h"
#include "simulator/linear_database.h"
#include "simulator/simulation.h"
#include "simulator/test/short_period_reference.h"
#include "simulator/trim.h"
#include "aircraft/twin_otter.h"
#include "tests/temp_dir.h"

using namespace tailsim;
using namespace tailsim::simulator;
namespace rb = tailsim::simulator::rigid_body;
using units::kDegree;

namespace {

constexpr double kSpeed = 55.0;                                          // m/s TAS
constexpr double kAltitude = 7000.0 * units::kFoot;                      // m
constexpr double kSlugFt2 = units::kSlug * units::kFoot * units::kFoot;  // kg m^2

TrimResult level_trim(const AeroDatabase& db, const AircraftSetup& s) {
  return simulator::test::level_trim(db, s, kSpeed, kAltitude);
}

// The flown states of a record, SI: airspeed, alpha, theta, altitude per sample.
// ... and the specific force nx, ny, nz-up (the accelerometers', g).
struct Flown {
  std::vector<double> v, alpha, q, theta, alt, ax, ay, az;
};

Flown steady(const TrimResult& t, std::size_t n) {
  const double theta = t.body[rb::kTheta];
  const auto same = [n](double x) { return std::vector<double>(n, x); };
  return {same(t.true_airspeed), same(t.alpha),         same(0.0), same(theta),
          same(kAltitude),       same(std::sin(theta)), same(0.0), same(-std::cos(theta))};
}

Flown flown(const SimulationHistory<double>& h) {
  Flown f;
  for (const auto& o : h.outputs) {
    f.v.push_back(o.airspeed);
    f.alpha.push_back(o.alpha);
    f.q.push_back(o.q);
    f.theta.push_back(o.theta);
    f.alt.push_back(o.altitude);
    f.ax.push_back(o.nx);
    f.ay.push_back(o.ny);
    f.az.push_back(-o.nz);
  }
  return f;
}

// A record as the NASA files have it (SIDPAC units, mass and inertia channels; symmetric
// flight: the lateral channels zero), with extra columns appended as given (header
// "name_unit", values in that unit).
struct Column {
  std::string header;
  std::vector<double> values;
};

std::filesystem::path write_record(const std::filesystem::path& dir, const std::string& name,
                                   const Flown& f, const MassProperties<double>& mass,
                                   const std::vector<double>& time,
                                   const std::vector<double>& elevator,
                                   const std::vector<Column>& extra = {}) {
  const std::filesystem::path path = dir / (name + ".csv");
  std::ofstream out(path);
  out << "# maneuver: " << name << "\n# ice: clean\n";
  out << "t_s,V_ft/s,alpha_deg,beta_deg,p_deg/s,q_deg/s,r_deg/s,phi_deg,theta_deg,psi_deg,"
         "alt_ft,ax_g,ay_g,az_g,elevator_deg,aileron_deg,rudder_deg,mass_slug,Ixx_slug-ft2,"
         "Iyy_slug-ft2,Izz_slug-ft2,Ixz_slug-ft2";
  for (const Column& c : extra) out << "," << c.header;
  out << "\n";
  out.precision(17);
  for (std::size_t k = 0; k < time.size(); ++k) {
    out << time[k] << "," << f.v[k] / units::kFoot << "," << f.alpha[k] / kDegree << ",0,0,"
        << f.q[k] / kDegree << ",0,0," << f.theta[k] / kDegree << ",0," << f.alt[k] / units::kFoot
        << "," << f.ax[k] << "," << f.ay[k] << "," << f.az[k] << "," << elevator[k] / kDegree
        << ",0,0," << mass.mass / units::kSlug << "," << mass.ixx / kSlugFt2 << ","
        << mass.iyy / kSlugFt2 << "," << mass.izz / kSlugFt2 << "," << mass.ixz / kSlugFt2;
    for (const Column& c : extra) out << "," << c.values[k];
    out << "\n";
  }
  return path;
}

std::vector<double> time_base(double duration) {
  std::vector<double> t;
  for (long k = 0; k * 0.02 <= duration + 1e-9; ++k) t.push_back(0.02 * static_cast<double>(k));
  return t;
}

// A doublet of 0.5 s each way from `start`.
std::vector<double> doublet(const std::vector<double>& time, double trim, double amplitude,
                            double start = 0.2) {
  std::vector<double> de;
  for (const double s : time) {
    const double u = s - start;
    de.push_back(trim + (u > 0.0 && u <= 0.5 ? amplitude : u > 0.5 && u <= 1.0 ? -amplitude : 0.0));
  }
  return de;
}

flight_data::Maneuver read_one(const std::filesystem::path& p) {
  auto ms = flight_data::read_maneuvers(p);
  REQUIRE(ms.size() == 1);
  return std::move(ms.front());
}

}  // namespace

TEST_CASE("a replay takes the record's inertia: doubled Iyy, the analytic short period",
          "[replay]") {
  // The same doublet record twice, once with the aircraft's Iyy, once with twice it. The
  // replay must read the inertia from the record (not the built-in table), and the free
  // response after the doublet must then have the frequency and damping of the two-state
  // model written out by hand for each inertia (2 %, linearization_test's bar).
  const LinearDatabaseInput in = uiuc_twin_otter_linear();
  const AeroDatabase db = make_linear_database(in);
  const tailsim::test::TempDir dir;
  double omega[2] = {0.0, 0.0};
  for (const int factor : {1, 2}) {
    AircraftSetup setup;
    setup.mass = aircraft::twin_otter().analysis_mass();
    setup.mass.iyy *= factor;
    const TrimResult t = level_trim(db, setup);
    const std::vector<double> time = time_base(6.0);
    const auto m =
        read_one(write_record(dir.path(), "iyy" + std::to_string(factor), steady(t, time.size()),
                              setup.mass, time, doublet(time, t.elevator, 0.25 * kDegree)));
    const workflows::ManeuverReplay r = workflows::replay_record(m, db);
    CHECK(r.setup.mass.iyy == Approx(setup.mass.iyy).epsilon(1e-12));
    CHECK(r.setup.mass.mass == Approx(setup.mass.mass).epsilon(1e-12));
    CHECK(r.setup.density_ratio == 1.0);  // no density channel: the standard day
    const SimulationHistory<double> h = workflows::run_replay(db, r);
    std::vector<double> tau, ys;
    for (std::size_t k = 0; k < h.time.size(); ++k)
      if (h.time[k] >= 1.6 - 1e-9) {
        tau.push_back(h.time[k] - 1.6);
        ys.push_back(h.outputs[k].alpha - t.alpha);
      }
    const Eigen::VectorXd y =
        Eigen::Map<Eigen::VectorXd>(ys.data(), static_cast<Eigen::Index>(ys.size()));
    const simulator::test::Fit fit = simulator::test::fit_damped_sinusoid(tau, y);
    const double w = std::hypot(fit.sigma, fit.omega_d), zeta = -fit.sigma / w;
    const simulator::test::Hand hand =
        simulator::test::hand_short_period(in, setup, kSpeed, kAltitude);
    INFO("Iyy x" << factor << ": fit omega_n " << w << ", zeta " << zeta << "; hand " << hand.omega
                 << ", " << hand.zeta);
    CHECK(w == Approx(hand.omega).epsilon(0.02));
    CHECK(zeta == Approx(hand.zeta).epsilon(0.02));
    omega[factor - 1] = w;
  }
  // The inertia matters: the frequency falls by about sqrt(2) (M_alpha dominates), far
  // beyond the 2 % above.
  CHECK(omega[0] / omega[1] > 1.3);
}

TEST_CASE("the start window recovers trim biases a record was flown with", "[replay]") {
  // Flown from its own trim with constant coefficient increments, then replayed on the
  // database without them: the window's equation error must give the increments back, and
  // the replay from the window must follow the record where the measured start drifts.
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  AircraftSetup flown_setup;
  flown_setup.mass = aircraft::twin_otter().analysis_mass();
  flown_setup.corrections.cz = 0.02;
  flown_setup.corrections.cm = -0.004;
  flown_setup.corrections.cx = 0.003;
  const TrimResult t = level_trim(db, flown_setup);
  const std::vector<double> time = time_base(8.0);
  const std::vector<double> de = doublet(time, t.elevator, 0.5 * kDegree, 1.5);
  AircraftInputs inputs = trim_inputs(t);
  inputs.pitch = time_table("elevator", "rad", time, de);
  const AircraftModel run(db, flown_setup, inputs);
  const SimulationHistory<double> h =
      simulate(run, run.steady_state(t.body, t.elevator), std::span<const double>(time));
  const tailsim::test::TempDir dir;
  const std::filesystem::path p =
      write_record(dir.path(), "biased", flown(h), flown_setup.mass, time, de);
  const auto m = read_one(p);
  workflows::ReplayStart start;
  start.window = workflows::StartWindowOptions{};
  const workflows::ManeuverReplay r = workflows::replay_record(m, db, start);
  REQUIRE(r.start);
  // The doublet starts at 1.5 s: the window is its longest, 1 s.
  CHECK(r.start->duration == Approx(1.0).margin(0.021));
  // Equation error of a steady window gives the increments back to the CSV's 17 digits.
  CHECK(r.setup.corrections.cz == Approx(0.02).margin(1e-9));
  CHECK(r.setup.corrections.cm == Approx(-0.004).margin(1e-9));
  // The record has no thrust: the replay's CT is trimmed at the start, so the X balance is
  // CT + CX bias, which the window must give back whatever the trim took.
  REQUIRE_FALSE(r.record.thrust_coefficient.empty());
  CHECK(r.setup.corrections.cx + r.record.thrust_coefficient.front() ==
        Approx(0.003 + t.thrust_coefficient).margin(1e-9));
  for (const double b : {r.setup.corrections.cy, r.setup.corrections.cl, r.setup.corrections.cn})
    CHECK(std::abs(b) < 1e-9);
  // Replayed from the window, the record is followed; from the measured first sample on
  // the unbiased database it drifts.
  const auto window_fit = workflows::replay_fit(m, workflows::run_replay(db, r));
  const auto measured_fit =
      workflows::replay_fit(m, workflows::run_replay(db, workflows::replay_record(m, db)));
  for (std::size_t i = 0; i < window_fit.size(); ++i)
    if (window_fit[i].channel == "alpha" || window_fit[i].channel == "theta") {
      INFO(window_fit[i].channel << ": U " << window_fit[i].fit.theil_u << " from the window, "
                                 << measured_fit[i].fit.theil_u << " from the first sample");
      CHECK(window_fit[i].fit.theil_u < 0.01);
      CHECK(measured_fit[i].fit.theil_u > 10.0 * window_fit[i].fit.theil_u);
    }
}

TEST_CASE("a replay flies in the day's air: the record's density over the standard one",
          "[replay]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  AircraftSetup setup;
  setup.mass = aircraft::twin_otter().analysis_mass();
  const TrimResult t = level_trim(db, setup);
  const std::vector<double> time = time_base(2.0);
  const double rho = standard_atmosphere(kAltitude).density_kg_m3 * 1.04;
  const double slug_ft3 = units::kSlug / (units::kFoot * units::kFoot * units::kFoot);
  const tailsim::test::TempDir dir;
  const auto with_rho =
      read_one(write_record(dir.path(), "rho", steady(t, time.size()), setup.mass, time,
                            std::vector<double>(time.size(), t.elevator),
                            {{"rho_slug/ft3", std::vector<double>(time.size(), rho / slug_ft3)}}));
  CHECK(workflows::replay_record(with_rho, db).setup.density_ratio == Approx(1.04).epsilon(1e-9));
  // Without rho, 2 qbar / V^2: qbar 3 % below the standard day's.
  const double qbar = 0.5 * standard_atmosphere(kAltitude).density_kg_m3 * 0.97 * kSpeed * kSpeed;
  const auto with_qbar =
      read_one(write_record(dir.path(), "qbar", steady(t, time.size()), setup.mass, time,
                            std::vector<double>(time.size(), t.elevator),
                            {{"qbar_Pa", std::vector<double>(time.size(), qbar)}}));
  CHECK(workflows::replay_record(with_qbar, db).setup.density_ratio ==
        Approx(0.97).epsilon(1e-6));  // V and alt go through the CSV's 17 digits in ft
}

TEST_CASE("the build-up moves the moments to the c.g.: M + d x F, and adds the biases",
          "[replay]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const FlightCondition<double> f{kSpeed, 4.0 * kDegree, 2.0 * kDegree, 0.01, 0.02, -0.01, 1500.0};
  const ControlSurfaces<double> u{-2.0 * kDegree, 1.0 * kDegree, -1.0 * kDegree};
  const AeroConfiguration<double> plain{0.0, 0.05, IceState::clean};
  const double eps = 0.02;
  const AeroBuildup<double> a = aero_buildup(db, f, u, plain, eps);
  BuildupCorrections c;
  c.transfer_x = 0.10, c.transfer_y = -0.02, c.transfer_z = 0.05;  // r_ref - r_cg, m
  c.cx = 0.001, c.cy = -0.002, c.cz = 0.003, c.cl = 1e-4, c.cm = -2e-4, c.cn = 3e-4;
  const AeroConfiguration<double> moved{0.0, 0.05, IceState::clean, &c};
  const AeroBuildup<double> b = aero_buildup(db, f, u, moved, eps);
  const double qs = 1500.0 * db.wing().area;
  // By hand: the aerodynamic force (thrust, along x through the c.g., excluded).
  const double fx = a.wrench.force.x() - a.thrust, fy = a.wrench.force.y(), fz = a.wrench.force.z();
  const double dx = c.transfer_x, dy = c.transfer_y, dz = c.transfer_z;
  const double want_moment[3] = {
      a.wrench.moment.x() + dy * fz - dz * fy + qs * db.wing().span * c.cl,
      a.wrench.moment.y() + dz * fx - dx * fz + qs * db.wing().chord * c.cm,
      a.wrench.moment.z() + dx * fy - dy * fx + qs * db.wing().span * c.cn};
  const double want_force[3] = {a.wrench.force.x() + qs * c.cx, fy + qs * c.cy, fz + qs * c.cz};
  for (int i = 0; i < 3; ++i) {
    CHECK(b.wrench.force[i] == Approx(want_force[i]).epsilon(1e-14));
    CHECK(b.wrench.moment[i] == Approx(want_moment[i]).epsilon(1e-12));
  }
  // A c.g. aft of the reference (d_x > 0) under lift (F_z < 0) pitches the nose up.
  CHECK(dz * fx - dx * fz > 0.0);
}

TEST_CASE("a replay moves the moments from the database's reference to the record's c.g.",
          "[replay]") {
  // Structural axes (station aft, buttline right, waterline up) to body axes (x forward,
  // y right, z down): d = r_ref - r_cg = (x_cg - x_ref, -y_cg, z_cg - z_ref).
  const LinearDatabaseInput in = uiuc_twin_otter_linear();
  AeroDatabase plain = make_linear_database(in);
  WingGeometry wing = plain.wing();
  wing.moment_reference = MomentReference{5.20, 0.30};
  const AeroDatabase db(plain.identity(), wing, plain.tail_geometry(), plain.wing_body(),
                        plain.tail(IceState::clean), plain.tail(IceState::iced), plain.downwash(),
                        plain.lateral());
  flight_data::Metadata md;
  md.source_file = "cg.csv";
  md.maneuver_id = "cg";
  md.mass_properties = flight_data::MassProperties{
      4500.0, 26000.0, 33000.0, 48000.0, 1500.0, std::array<double, 3>{5.25, 0.01, 0.28}};
  const auto si = [](const char* u) { return units::parse(u); };
  const flight_data::Maneuver m(md, {{"t", si("s"), {0.0, 0.02}},
                                     {"V", si("m/s"), {55.0, 55.0}},
                                     {"alpha", si("rad"), {0.05, 0.05}},
                                     {"theta", si("rad"), {0.05, 0.05}},
                                     {"alt", si("m"), {2000.0, 2000.0}},
                                     {"elevator", si("rad"), {0.0, 0.0}}});
  const workflows::ManeuverReplay r = workflows::replay_record(m, db);
  CHECK(r.cg_transferred);
  CHECK(r.setup.corrections.transfer_x == Approx(0.05).epsilon(1e-12));
  CHECK(r.setup.corrections.transfer_y == Approx(-0.01).epsilon(1e-12));
  CHECK(r.setup.corrections.transfer_z == Approx(-0.02).epsilon(1e-12));
  // Without a moment reference in the database the record's c.g. is taken for it.
  CHECK_FALSE(workflows::replay_record(m, plain).cg_transferred);
  CHECK_FALSE(workflows::replay_record(m, plain).setup.corrections.any());
}

// The JSBSim export, read back with libxml2 (well-formedness) and evaluated by a small
// interpreter of the JSBSim elements it uses (written here from the JSBSim manual's
// definitions: sum, product, difference, quotient, max, sin, cos, gt, ifthen, value,
// property, 1-3-D tables with linear interpolation clamped at the ends; <property value>
// declarations, <system> channels of <fcs_function> with <output>, and JSBSim's frame
// order: Propagate, Systems, Auxiliary, Aerodynamics with its functions cached, Aircraft,
// Accelerations). Checked against: every database table at every breakpoint (exact), the
// database's own multilinear lookup between breakpoints, the simulator's build-up
// (aero_buildup.h), and a doublet flown by the exported aircraft against tailsim's own run.
#include "database_builder/jsbsim_export.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <unistd.h>
#include <algorithm>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atmosphere.h"
#include "core/units.h"
#include "database_builder/jsbsim_aircraft.h"
#include "simulator/aero_buildup.h"
#include "simulator/aircraft_model.h"
#include "simulator/linear_database.h"
#include "simulator/loading_table.h"
#include "simulator/simulation.h"
#include "simulator/trim.h"

namespace {

using namespace tailsim;
using namespace tailsim::database_builder;

std::string text_of(const xmlNode* n) {
  xmlChar* c = xmlNodeGetContent(n);
  std::string s(reinterpret_cast<const char*>(c));
  xmlFree(c);
  const auto b = s.find_first_not_of(" \t\n"), e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}
std::string name_of(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }
std::string attribute(const xmlNode* n, const char* key) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(key));
  if (v == nullptr) return {};
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}
std::vector<const xmlNode*> elements(const xmlNode* parent) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = parent->children; c != nullptr; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  return out;
}
std::vector<std::vector<double>> number_lines(const std::string& text) {
  std::vector<std::vector<double>> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::vector<double> v;
    for (double x; ls >> x;) v.push_back(x);
    if (!v.empty()) lines.push_back(std::move(v));
  }
  return lines;
}

// Clamped linear interpolation of y(x) over increasing xs.
double lerp(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const std::size_t i = std::upper_bound(xs.begin(), xs.end(), x) - xs.begin() - 1;
  const double t = (x - xs[i]) / (xs[i + 1] - xs[i]);
  return (1.0 - t) * ys[i] + t * ys[i + 1];
}

class Document {
 public:
  explicit Document(const std::string& xml)
      : doc_(xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "export.xml", nullptr,
                           XML_PARSE_NONET),
             xmlFreeDoc) {
    if (!doc_) throw std::runtime_error("not well-formed XML");
    root_ = xmlDocGetRootElement(doc_.get());
  }
  const xmlNode* root() const { return root_; }

 private:
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> doc_;
  const xmlNode* root_ = nullptr;
};

class Evaluator {
 public:
  Evaluator(const xmlNode* aerodynamics, std::map<std::string, double> inputs)
      : inputs_(std::move(inputs)) {
    for (const xmlNode* e : elements(aerodynamics)) {
      if (name_of(e) == "function") {
        functions_[attribute(e, "name")] = e;
        order_.push_back(attribute(e, "name"));
      }
      if (name_of(e) == "property") inputs_.emplace(text_of(e), std::stod(attribute(e, "value")));
      if (name_of(e) == "axis")
        for (const xmlNode* f : elements(e)) axes_[attribute(e, "name")] = f;
    }
  }
  double property(const std::string& name) {
    if (auto i = inputs_.find(name); i != inputs_.end()) return i->second;
    if (auto c = cache_.find(name); c != cache_.end()) return c->second;
    const auto f = functions_.find(name);
    if (f == functions_.end()) throw std::runtime_error("unknown property " + name);
    return cache_[name] = function(f->second);
  }
  double axis(const std::string& name) { return function(axes_.at(name)); }
  bool has_function(const std::string& name) const { return functions_.contains(name); }
  /// A property the simulation or a component sets (replaces its value).
  void set(const std::string& name, double v) { inputs_[name] = v; }
  /// A <property value> declaration: the value unless the property exists already.
  void declare(const std::string& name, double v) { inputs_.emplace(name, v); }
  /// The aerodynamics of one frame: every function evaluated in document order and held
  /// (JSBSim's RunPreFunctions) until the next frame's.
  void run_functions() {
    cache_.clear();
    for (const std::string& name : order_) property(name);
  }
  /// The value of a <function> element (an fcs_function's).
  double function(const xmlNode* f) {
    for (const xmlNode* e : elements(f))
      if (name_of(e) != "description") return eval(e);
    throw std::runtime_error("empty function");
  }

 private:
  double eval(const xmlNode* n) {
    const std::string tag = name_of(n);
    if (tag == "value") return std::stod(text_of(n));
    if (tag == "property") return property(text_of(n));
    if (tag == "table") return table(n);
    std::vector<double> a;
    for (const xmlNode* c : elements(n)) a.push_back(eval(c));
    if (tag == "sum") {
      double s = 0.0;
      for (double x : a) s += x;
      return s;
    }
    if (tag == "product") {
      double p = 1.0;
      for (double x : a) p *= x;
      return p;
    }
    if (tag == "difference") {
      double d = a.at(0);
      for (std::size_t i = 1; i < a.size(); ++i) d -= a[i];
      return d;
    }
    if (tag == "quotient") return a.at(0) / a.at(1);
    if (tag == "max") return *std::max_element(a.begin(), a.end());
    if (tag == "sin") return std::sin(a.at(0));
    if (tag == "cos") return std::cos(a.at(0));
    if (tag == "gt") return a.at(0) > a.at(1) ? 1.0 : 0.0;
    if (tag == "ifthen") return a.at(0) != 0.0 ? a.at(1) : a.at(2);
    throw std::runtime_error("unsupported element " + tag);
  }
  double table(const xmlNode* t) {
    std::vector<std::string> vars;
    std::vector<const xmlNode*> data;
    for (const xmlNode* e : elements(t)) {
      if (name_of(e) == "independentVar") vars.push_back(text_of(e));
      if (name_of(e) == "tableData") data.push_back(e);
    }
    const auto two_d = [&](const xmlNode* d) {
      auto parsed = lines_.find(d);
      if (parsed == lines_.end()) parsed = lines_.emplace(d, number_lines(text_of(d))).first;
      const auto& lines = parsed->second;
      std::vector<double> rows, values;
      if (vars.size() == 1) {
        for (const auto& l : lines) {
          rows.push_back(l.at(0));
          values.push_back(l.at(1));
        }
        return lerp(rows, values, property(vars[0]));
      }
      const std::vector<double>& cols = lines.at(0);
      std::vector<double> at_col;
      for (std::size_t r = 1; r < lines.size(); ++r) {
        rows.push_back(lines[r].at(0));
        std::vector<double> row(lines[r].begin() + 1, lines[r].end());
        REQUIRE(row.size() == cols.size());
        at_col.push_back(lerp(cols, row, property(vars[1])));
      }
      return lerp(rows, at_col, property(vars[0]));
    };
    if (vars.size() < 3) return two_d(data.at(0));
    std::vector<double> pages, values;
    for (const xmlNode* d : data) {
      pages.push_back(std::stod(attribute(d, "breakPoint")));
      values.push_back(two_d(d));
    }
    return lerp(pages, values, property(vars[2]));
  }

  std::map<std::string, double> inputs_;
  std::map<std::string, double> cache_;
  std::map<std::string, const xmlNode*> functions_;
  std::vector<std::string> order_;
  std::map<std::string, const xmlNode*> axes_;
  std::map<const xmlNode*, std::vector<std::vector<double>>> lines_;  // parsed tableData
};

struct NamedTable {
  std::string path;
  const GriddedTable* table;
};

std::vector<NamedTable> all_tables(const AeroDatabase& db) {
  std::vector<NamedTable> t;
  const WingBodyTables& wb = db.wing_body();
  for (const GriddedTable* x : {&wb.cx, &wb.cz, &wb.cm, &wb.cz_q, &wb.cm_q, &wb.cm0_trim_bias})
    t.push_back({"wing_body/" + x->name(), x});
  t.push_back({"downwash/epsilon", &db.downwash().epsilon});
  t.push_back({"downwash/depsilon_dalpha", &db.downwash().depsilon_dalpha});
  for (IceState ice : {IceState::clean, IceState::iced}) {
    const TailTables& tt = db.tail(ice);
    const std::string g = ice == IceState::clean ? "tail/clean/" : "tail/iced/";
    t.push_back({"eta_t/" + tt.eta.name(), &tt.eta});
    for (const GriddedTable* x : {&tt.lift, &tt.drag, &tt.pitching_moment, &tt.hinge_moment})
      t.push_back({g + x->name(), x});
  }
  const LateralTables& l = db.lateral();
  for (const GriddedTable* x :
       {&l.cy_beta, &l.cy_p, &l.cy_r, &l.cy_aileron, &l.cy_rudder, &l.cl_beta, &l.cl_p, &l.cl_r,
        &l.cl_aileron, &l.cl_rudder, &l.cn_beta, &l.cn_p, &l.cn_r, &l.cn_aileron, &l.cn_rudder})
    t.push_back({"lateral/" + x->name(), x});
  return t;
}

// Inputs that place the table lookup at `query` (one value per table axis).
std::map<std::string, double> inputs_for(const GriddedTable& t, const std::vector<double>& query) {
  std::map<std::string, double> in;
  for (std::size_t i = 0; i < query.size(); ++i)
    in[jsbsim_property_for_axis(t.grid().axis(i).name)] = query[i];
  return in;
}

// A database with several breakpoints on every axis (so the export's 1-, 2-, 3- and 4-D
// paths are all used) and smooth, non-separable values: each table is
// c0 + sum_i c_i x_i + c_x sin(x_0 + 2 x_1) cos(x_last) with coefficients from the name.
GriddedTable make_table(const std::string& name, const std::string& unit,
                        const std::vector<Axis>& axes) {
  std::size_t h = 0;
  for (char ch : name) h = h * 131 + static_cast<unsigned char>(ch);
  const auto coef = [&](int i) { return 0.01 * static_cast<double>((h >> (3 * i)) % 97) - 0.45; };
  std::vector<std::size_t> shape;
  std::size_t n = 1;
  for (const Axis& a : axes) {
    shape.push_back(a.breakpoints.size());
    n *= a.breakpoints.size();
  }
  std::vector<double> values(n);
  std::vector<double> x(axes.size());
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t rest = k;
    for (std::size_t i = axes.size(); i-- > 0;) {
      x[i] = axes[i].breakpoints[rest % shape[i]];
      rest /= shape[i];
    }
    double v = coef(0);
    for (std::size_t i = 0; i < x.size(); ++i) v += coef(static_cast<int>(i) + 1) * x[i];
    v += coef(7) * std::sin(x[0] + 2.0 * (x.size() > 1 ? x[1] : 0.0)) * std::cos(x.back());
    values[k] = v;
  }
  return GriddedTable(name, unit, "synthetic test table", axes, values);
}

const AeroDatabase& reference() {
  static const AeroDatabase db = [] {
    const double d = units::kDegree;
    const auto axis = [](const char* name, const char* unit, std::vector<double> b) {
      return Axis{name, unit, std::move(b), OutOfRange::clamp};
    };
    const Axis alpha = axis("alpha", "rad", {-10 * d, -2 * d, 4 * d, 12 * d, 20 * d});
    const Axis flap = axis("flap", "rad", {0.0, 10 * d, 20 * d});
    const Axis ct = axis("thrust_coefficient", "1", {0.0, 0.1, 0.2});
    const Axis v = axis("airspeed", "m/s", {30.0, 50.0, 70.0});
    const Axis at = axis("alpha_tail", "rad", {-20 * d, -8 * d, 0.0, 8 * d, 20 * d});
    const Axis de = axis("elevator", "rad", {-20 * d, 0.0, 20 * d});
    const auto config = [&](const char* n, const char* u) {
      return make_table(n, u, {alpha, flap, ct});
    };
    const auto af = [&](const char* n) { return make_table(n, "1/rad", {alpha, flap}); };
    const auto tail = [&](const std::string& ice) {
      return TailTables{make_table("CL_t", "1", {at, de}), make_table("CD_t", "1", {at, de}),
                        make_table("Cm_t", "1", {at, de}), make_table("Ch_t", "1", {at, de}),
                        make_table("eta_t_" + ice, "1", {flap, ct})};
    };
    const simulator::LinearDatabaseInput in = simulator::uiuc_twin_otter_linear();
    return AeroDatabase(
        DatabaseIdentity{"export test", "synthetic", DatabaseKind::candidate, "test"}, in.wing,
        in.tail,
        WingBodyTables{config("CX_wb", "1"), config("CZ_wb", "1"), config("Cm_wb", "1"),
                       af("CZq_wb"), af("Cmq_wb"), config("Cm0_trim_bias", "1")},
        tail("clean"), tail("iced"),
        DownwashTables{make_table("epsilon", "rad", {alpha, flap, ct, v}),
                       make_table("depsilon_dalpha", "1", {alpha, flap, ct, v})},
        LateralTables{af("CY_beta"), af("CY_p"), af("CY_r"), af("CY_da"), af("CY_dr"),
                      af("Cl_beta"), af("Cl_p"), af("Cl_r"), af("Cl_da"), af("Cl_dr"),
                      af("Cn_beta"), af("Cn_p"), af("Cn_r"), af("Cn_da"), af("Cn_dr")});
  }();
  return db;
}

TEST_CASE("the export is well-formed XML with the six JSBSim axes") {
  const std::string xml = jsbsim_aerodynamics_xml(reference(), {"1.0.0", std::string(64, '0')});
  const Document doc(xml);
  CHECK(name_of(doc.root()) == "aerodynamics");
  std::vector<std::string> axes;
  for (const xmlNode* e : elements(doc.root()))
    if (name_of(e) == "axis") axes.push_back(attribute(e, "name"));
  CHECK(axes == std::vector<std::string>{"X", "Y", "Z", "ROLL", "PITCH", "YAW"});
  // Every aero/tailsim property is defined (function or declaration) before it is used,
  // so no JSBSim version needs late binding.
  std::set<std::string> defined;
  std::function<void(const xmlNode*, const std::string&)> uses = [&](const xmlNode* n,
                                                                     const std::string& in) {
    for (const xmlNode* c : elements(n)) {
      if (name_of(c) == "property" || name_of(c) == "independentVar") {
        const std::string p = text_of(c);
        INFO(in << " uses " << p);
        if (p.starts_with("aero/tailsim/")) CHECK(defined.contains(p));
      } else {
        uses(c, in);
      }
    }
  };
  // The lagged downwash comes from the <system>, which JSBSim loads before the
  // aerodynamics; it defines it as its state (declaration and last component).
  const Document system(jsbsim_downwash_lag_xml(reference()));
  CHECK(name_of(system.root()) == "system");
  std::set<std::string> from_system;
  for (const xmlNode* e : elements(system.root())) {
    if (name_of(e) == "property") from_system.insert(text_of(e));
    if (name_of(e) == "channel")
      for (const xmlNode* c : elements(e)) from_system.insert(attribute(c, "name"));
  }
  CHECK(from_system.contains("aero/tailsim/downwash/epsilon-lagged-rad"));
  defined.insert("aero/tailsim/downwash/epsilon-lagged-rad");
  for (const xmlNode* e : elements(doc.root())) {
    if (name_of(e) == "property") defined.insert(text_of(e));
    if (name_of(e) == "function" || name_of(e) == "axis") {
      uses(e, attribute(e, "name"));
      defined.insert(attribute(e, "name"));
    }
  }
  CHECK(defined.size() > 40);
  // Every aero/tailsim property the system reads is its own or one of the aerodynamics'
  // functions (late-bound: JSBSim loads systems first). No propulsion property anywhere.
  std::function<void(const xmlNode*)> system_uses = [&](const xmlNode* n) {
    for (const xmlNode* c : elements(n)) {
      if (name_of(c) == "property" && n != system.root()) {
        const std::string p = text_of(c);
        INFO("system uses " << p);
        if (p.starts_with("aero/tailsim/")) CHECK((defined.contains(p) || from_system.contains(p)));
      }
      system_uses(c);
    }
  };
  system_uses(system.root());
  CHECK(xml.find("forces/fbx-prop") == std::string::npos);
  CHECK(xml.find("propulsion/") == std::string::npos);
  CHECK(xml == jsbsim_aerodynamics_xml(reference(), {"1.0.0", std::string(64, '0')}));
}

TEST_CASE("every table reads back exactly at its breakpoints and multilinearly between") {
  const AeroDatabase& db = reference();
  const Document doc(jsbsim_aerodynamics_xml(db, {"test", ""}));
  std::size_t four_d = 0;
  for (const NamedTable& nt : all_tables(db)) {
    INFO(nt.path);
    const GriddedTable& t = *nt.table;
    const std::vector<std::size_t> shape = t.grid().shape();
    std::size_t varying = 0;
    for (std::size_t n : shape) varying += n > 1;
    four_d += varying > 3;
    const std::string name = "aero/tailsim/" + nt.path;
    std::vector<double> query(shape.size());
    for (std::size_t k = 0; k < t.values().size(); ++k) {
      std::size_t rest = k;
      for (std::size_t i = shape.size(); i-- > 0;) {
        query[i] = t.grid().axis(i).breakpoints[rest % shape[i]];
        rest /= shape[i];
      }
      Evaluator e(doc.root(), inputs_for(t, query));
      REQUIRE(e.has_function(name));
      // Exact: 17 significant digits read back bit for bit, and interpolation at a
      // breakpoint has weight exactly 1.
      CHECK(e.property(name) == t.values()[k]);
    }
    // Between breakpoints (cell midpoints along every axis): the same multilinear value.
    for (std::size_t i = 0; i < shape.size(); ++i) {
      const std::vector<double>& b = t.grid().axis(i).breakpoints;
      query[i] = b.size() > 1 ? 0.5 * (b[0] + b[1]) + 0.25 * (b[1] - b[0]) : b[0];
    }
    Evaluator e(doc.root(), inputs_for(t, query));
    // Rounding only: the two evaluate the same blend in another order.
    CHECK(e.property(name) ==
          Approx(t(std::span<const double>(query))).epsilon(1e-12).margin(1e-15));
  }
  CHECK(four_d >= 1);  // the downwash table exercises the hat-function decomposition
}

TEST_CASE("forces and moments equal the simulator's build-up with the lagged downwash") {
  const AeroDatabase& db = reference();
  const Document doc(jsbsim_aerodynamics_xml(db, {"test", ""}));
  constexpr double kFt = units::kFoot;
  constexpr double kLbf = units::kPoundForce;
  const double deg = units::kDegree;
  struct Case {
    double v, alpha, beta, p, q, r, de, da, dr, flap, ct;
    IceState ice;
  };
  // Inside the tables' ranges (JSBSim clamps where the database may extrapolate).
  const Case cases[] = {
      {50.0, 2 * deg, 1 * deg, 0.05, 0.03, -0.02, -3 * deg, 2 * deg, -1 * deg, 0.0, 0.05,
       IceState::clean},
      {40.0, 6 * deg, -2 * deg, -0.1, -0.05, 0.04, 5 * deg, -1 * deg, 3 * deg, 10 * deg, 0.1,
       IceState::iced},
      {60.0, -1 * deg, 0.0, 0.0, 0.1, 0.0, -8 * deg, 0.0, 0.0, 20 * deg, 0.0, IceState::iced},
  };
  for (const Case& c : cases) {
    const double rho = 1.225, qbar = 0.5 * rho * c.v * c.v;
    simulator::FlightCondition<double> f{c.v, c.alpha, c.beta, c.p, c.q, c.r, qbar};
    simulator::ControlSurfaces<double> s{c.de, c.da, c.dr};
    simulator::AeroConfiguration<double> k{c.flap, c.ct, c.ice};
    // A lagged downwash away from the steady one: the tail must see eps_lag, not eps.
    const double eps_lag = db.downwash().epsilon(c.alpha, c.flap, c.ct, c.v) + 0.3 * deg;
    const auto sim = simulator::aero_buildup(db, f, s, k, eps_lag);

    const double qbar_psf = qbar / kLbf * kFt * kFt;
    Evaluator e(doc.root(), {{"velocities/vt-fps", c.v / kFt},
                             {"aero/alpha-rad", c.alpha},
                             {"aero/beta-rad", c.beta},
                             {"velocities/p-aero-rad_sec", c.p},
                             {"velocities/q-aero-rad_sec", c.q},
                             {"velocities/r-aero-rad_sec", c.r},
                             {"aero/qbar-psf", qbar_psf},
                             {"aero/tailsim/thrust-coefficient", c.ct},
                             {"aero/tailsim/downwash/epsilon-lagged-rad", eps_lag},
                             {"fcs/elevator-pos-rad", c.de},
                             {"fcs/left-aileron-pos-rad", c.da},
                             {"fcs/rudder-pos-rad", c.dr},
                             {"fcs/flap-pos-rad", c.flap},
                             {"aero/tailsim/ice", c.ice == IceState::iced ? 1.0 : 0.0}});
    // JSBSim's X excludes thrust (the aircraft's external force adds it).
    const double scale = 1e-9;  // relative: unit conversions and summation order only
    const double force = kLbf, moment = kLbf * kFt;
    CHECK(e.axis("X") * force == Approx(sim.wrench.force.x() - sim.thrust).epsilon(scale));
    CHECK(e.axis("Y") * force == Approx(sim.wrench.force.y()).epsilon(scale).margin(1e-9));
    CHECK(e.axis("Z") * force == Approx(sim.wrench.force.z()).epsilon(scale));
    CHECK(e.axis("ROLL") * moment == Approx(sim.wrench.moment.x()).epsilon(scale).margin(1e-9));
    CHECK(e.axis("PITCH") * moment == Approx(sim.wrench.moment.y()).epsilon(scale));
    CHECK(e.axis("YAW") * moment == Approx(sim.wrench.moment.z()).epsilon(scale).margin(1e-9));
    CHECK(e.property("aero/tailsim/hinge-moment-ftlbf") * moment ==
          Approx(sim.hinge_moment).epsilon(scale));
    CHECK(e.property("aero/tailsim/alpha-tail-rad") == Approx(sim.alpha_tail).epsilon(1e-12));
  }
}

// The components of a <system>, in document order, after its declarations went into `e`.
std::vector<const xmlNode*> load_system(const xmlNode* system, Evaluator& e) {
  std::vector<const xmlNode*> components;
  for (const xmlNode* n : elements(system)) {
    if (name_of(n) == "property") e.declare(text_of(n), std::stod(attribute(n, "value")));
    if (name_of(n) == "channel")
      for (const xmlNode* c : elements(n)) {
        REQUIRE(name_of(c) == "fcs_function");  // the only component the export writes
        components.push_back(c);
      }
  }
  return components;
}

// FGFCS::Run: each component in order reads the properties as they are and writes its
// output property (its name) and any <output>.
void run_system(const std::vector<const xmlNode*>& components, Evaluator& e) {
  for (const xmlNode* c : components) {
    const xmlNode* f = nullptr;
    std::vector<std::string> outputs{attribute(c, "name")};
    for (const xmlNode* n : elements(c)) {
      if (name_of(n) == "function") f = n;
      if (name_of(n) == "output") outputs.push_back(text_of(n));
    }
    REQUIRE(f != nullptr);
    const double v = e.function(f);
    for (const std::string& o : outputs) e.set(o, v);
  }
}

const xmlNode* child(const xmlNode* parent, const std::string& name) {
  for (const xmlNode* c : elements(parent))
    if (name_of(c) == name) return c;
  throw std::runtime_error("no element " + name);
}

TEST_CASE("the downwash-lag system steps tailsim's lag equation from the previous frame") {
  const AeroDatabase& db = reference();
  const Document aero(jsbsim_aerodynamics_xml(db, {"test", ""}));
  const Document system(jsbsim_downwash_lag_xml(db));
  constexpr double kFt = units::kFoot;
  const double deg = units::kDegree;
  // The previous frame's state as JSBSim's Auxiliary and Accelerations left it.
  const double v = 55.0, alpha = 4.0 * deg, flap = 10.0 * deg, ct = 0.07;
  const double u = v * std::cos(alpha), w = v * std::sin(alpha);
  const double u_dot = -0.4, w_dot = 2.5;  // m/s^2
  Evaluator e(aero.root(), {{"velocities/vt-fps", v / kFt},
                            {"velocities/u-aero-fps", u / kFt},
                            {"velocities/w-aero-fps", w / kFt},
                            {"accelerations/udot-ft_sec2", u_dot / kFt},
                            {"accelerations/wdot-ft_sec2", w_dot / kFt},
                            {"aero/alpha-rad", alpha},
                            {"fcs/flap-pos-rad", flap},
                            {"aero/tailsim/thrust-coefficient", ct},
                            {"aero/beta-rad", 0.0},
                            {"aero/qbar-psf", 40.0},
                            {"velocities/p-aero-rad_sec", 0.0},
                            {"velocities/q-aero-rad_sec", 0.1},
                            {"velocities/r-aero-rad_sec", 0.0},
                            {"fcs/elevator-pos-rad", 0.0},
                            {"fcs/left-aileron-pos-rad", 0.0},
                            {"fcs/rudder-pos-rad", 0.0}});
  const std::vector<const xmlNode*> components = load_system(system.root(), e);
  CHECK(components.size() == 3);
  e.run_functions();  // the previous frame's aerodynamics, cached
  const double eps = db.downwash().epsilon(alpha, flap, ct, v);
  const double slope = db.downwash().depsilon_dalpha(alpha, flap, ct, v);
  REQUIRE(e.property("aero/tailsim/downwash/epsilon") == Approx(eps).epsilon(1e-12));

  // Integration suspended (RunIC, trim): the steady value, as tailsim starts a run.
  e.set("simulation/dt", 0.0);
  run_system(components, e);
  CHECK(e.property("aero/tailsim/downwash/epsilon-lagged-rad") == eps);

  // Running: one explicit Euler step of simulator/downwash_lag.h from eps_lag.
  const double eps_lag = eps - 0.4 * deg, dt = 0.002;
  e.set("aero/tailsim/downwash/epsilon-lagged-rad", eps_lag);
  e.set("simulation/dt", dt);
  run_system(components, e);
  const double alpha_rate = simulator::angle_of_attack_rate(u, w, u_dot, w_dot);
  const double rate = simulator::downwash_lag_derivative(
      eps_lag, eps, slope * alpha_rate, db.tail_geometry().downwash_lag_length / v);
  CHECK(e.property("aero/tailsim/downwash/alpha-rate-rad_sec") ==
        Approx((u * w_dot - w * u_dot) / (u * u + w * w)).epsilon(1e-12));
  CHECK(e.property("aero/tailsim/downwash/lag-rate-rad_sec") == Approx(rate).epsilon(1e-12));
  CHECK(e.property("aero/tailsim/downwash/epsilon-lagged-rad") ==
        Approx(eps_lag + dt * rate).epsilon(1e-14));
}

// ---- The complete aircraft, flown. ----

// A database that flies (the linear reference model) with the Twin Otter's mass properties.
const AeroDatabase& flying() {
  static const AeroDatabase db = [] {
    const AeroDatabase l = simulator::make_linear_database(simulator::uiuc_twin_otter_linear());
    // Seed Table 3.1 at 10,000 lb (its two loadings, data/aircraft/dhc6_twin_otter.toml).
    const simulator::MassProperties<double> m = simulator::LoadingTable{
        {{9943.0, 26189.0, 33459.0, 47918.0, 1490.0},
         {10957.0, 26659.0, 34649.0, 51648.0,
          1560.0}}}.at(10000.0);
    const AircraftMassProperties mp{
        m.mass, m.ixx, m.iyy, m.izz, m.ixz, CgLocation{5.2, 1.1}, "test: seed Table 3.1"};
    return AeroDatabase(l.identity(), l.wing(), l.tail_geometry(), l.wing_body(),
                        l.tail(IceState::clean), l.tail(IceState::iced), l.downwash(), l.lateral(),
                        l.envelope(), mp);
  }();
  return db;
}

simulator::AircraftSetup flying_setup(IceState ice, double flap) {
  simulator::AircraftSetup setup;
  setup.flap = flap;
  setup.ice = ice;
  const AircraftMassProperties& m = *flying().mass_properties();
  setup.mass = {m.mass, m.ixx, m.iyy, m.izz, m.ixz};
  return setup;
}

struct Flown {
  simulator::TrimResult trim;
  JsbsimTrimPoint point;
};

Flown trimmed(double kcas, double alt_ft, double flap, IceState ice) {
  simulator::TrimRequest r;
  r.airspeed = kcas * units::kKnot;
  r.calibrated = true;
  r.altitude = alt_ft * units::kFoot;
  const simulator::TrimResult t = simulator::trim(flying(), flying_setup(ice, flap), r);
  REQUIRE(t.trimmed());
  namespace rb = simulator::rigid_body;
  JsbsimTrimPoint p{t.body[rb::kAltitude],
                    t.body[rb::kU],
                    t.body[rb::kW],
                    t.body[rb::kTheta],
                    t.elevator,
                    t.thrust_coefficient,
                    flap,
                    ice,
                    "test trim"};
  return {t, p};
}

// The doublet: +-2 deg of elevator about trim, ramps of 0.05 s (tailsim's time table is
// linear between these points; the JSBSim script sets the same value each frame).
const std::vector<double> kDoubletTimes{0.0, 1.0, 1.05, 2.0, 2.05, 3.0, 3.05, 100.0};
const std::vector<double> kDoubletDeg{0.0, 0.0, 2.0, 2.0, -2.0, -2.0, 0.0, 0.0};
double doublet(double t) { return lerp(kDoubletTimes, kDoubletDeg, t) * units::kDegree; }

struct Histories {
  std::vector<double> alpha, q, theta, nz, v;
};

// The exported aircraft flown frame by frame in JSBSim's order (FGFDMExec::Run: Propagate,
// script, Systems, Auxiliary, Aerodynamics, external force, Accelerations), with explicit
// Euler for the rigid body (flat earth, tailsim's atmosphere and gravity, the JSBSim
// mass_balance and reset00 values read back from the files). RunIC is two frames with
// dt = 0. Samples every `every` frames. `lag` false: the tail sees the steady eps (the
// old quasi-steady export), to show what the comparison detects.
Histories fly_export(const Flown& f, double dt, double duration, int every, bool lag = true) {
  constexpr double kFt = units::kFoot, kLbf = units::kPoundForce;
  const double g = units::kStandardGravity;
  const std::vector<JsbsimFile> files =
      jsbsim_aircraft_files(flying(), {"test", ""}, f.point, "tailsim_test");
  REQUIRE(files.size() == 2);
  const Document aircraft(files[0].text), ic(files[1].text);
  REQUIRE(name_of(aircraft.root()) == "fdm_config");
  const xmlNode* mass_balance = child(aircraft.root(), "mass_balance");
  const double mass = std::stod(text_of(child(mass_balance, "emptywt")));  // unit KG
  const double iyy = std::stod(text_of(child(mass_balance, "iyy")));       // unit KG*M2
  Evaluator e(child(aircraft.root(), "aerodynamics"), {});
  std::vector<const xmlNode*> components;
  for (const xmlNode* n : elements(aircraft.root()))
    if (name_of(n) == "system")
      for (const xmlNode* c : load_system(n, e)) components.push_back(c);
  const xmlNode* thrust =
      child(child(child(aircraft.root(), "external_reactions"), "force"), "function");

  double u = std::stod(text_of(child(ic.root(), "ubody")));  // M/SEC
  double w = std::stod(text_of(child(ic.root(), "wbody")));
  double theta = std::stod(text_of(child(ic.root(), "theta")));  // RAD
  double h = std::stod(text_of(child(ic.root(), "altitude")));   // M
  double q = 0.0, u_dot = 0.0, w_dot = 0.0, q_dot = 0.0, h_dot = 0.0;
  double nz = 1.0;
  const auto auxiliary = [&] {
    const double v = std::hypot(u, w);
    const double qbar = 0.5 * standard_static_air(h).density_kg_m3() * v * v;
    e.set("velocities/vt-fps", v / kFt);
    e.set("velocities/u-aero-fps", u / kFt);
    e.set("velocities/w-aero-fps", w / kFt);
    e.set("velocities/p-aero-rad_sec", 0.0);
    e.set("velocities/q-aero-rad_sec", q);
    e.set("velocities/r-aero-rad_sec", 0.0);
    e.set("aero/alpha-rad", std::atan2(w, u));
    e.set("aero/beta-rad", 0.0);
    e.set("aero/qbar-psf", qbar / kLbf * kFt * kFt);
  };
  // Properties JSBSim creates at 0 before any frame: surfaces without an FCS, and the
  // accelerations (Accelerations runs last in a frame).
  for (const char* p : {"fcs/left-aileron-pos-rad", "fcs/rudder-pos-rad",
                        "accelerations/udot-ft_sec2", "accelerations/wdot-ft_sec2"})
    e.set(p, 0.0);
  auxiliary();  // FGFDMExec::Initialize: Auxiliary->SetInitialState
  const auto frame = [&](double t, double step) {
    theta += step * q;  // Propagate: every state from the previous frame's derivatives
    u += step * u_dot;
    w += step * w_dot;
    q += step * q_dot;
    h += step * h_dot;
    e.set("simulation/dt", step);
    e.set("tailsim/elevator-delta-rad", doublet(t));  // the script
    run_system(components, e);
    auxiliary();
    if (!lag) {
      e.run_functions();
      e.set("aero/tailsim/downwash/epsilon-lagged-rad",
            e.property("aero/tailsim/downwash/epsilon"));
    }
    e.run_functions();
    const double x_force = e.axis("X") * kLbf + e.function(thrust) * kLbf;
    const double z_force = e.axis("Z") * kLbf;
    const double moment = e.axis("PITCH") * kLbf * kFt;
    u_dot = x_force / mass - g * std::sin(theta) - q * w;
    w_dot = z_force / mass + g * std::cos(theta) + q * u;
    q_dot = moment / iyy;
    h_dot = u * std::sin(theta) - w * std::cos(theta);
    nz = -z_force / (mass * g);
    e.set("accelerations/udot-ft_sec2", u_dot / kFt);
    e.set("accelerations/wdot-ft_sec2", w_dot / kFt);
  };
  frame(0.0, 0.0);  // RunIC: Initialize's Run and RunIC's Run, integration suspended
  frame(0.0, 0.0);
  Histories out;
  const auto sample = [&] {
    out.alpha.push_back(std::atan2(w, u));
    out.q.push_back(q);
    out.theta.push_back(theta);
    out.nz.push_back(nz);
    out.v.push_back(std::hypot(u, w));
  };
  sample();
  const long frames = std::lround(duration / dt);
  for (long n = 1; n <= frames; ++n) {
    frame(static_cast<double>(n) * dt, dt);
    if (n % every == 0) sample();
  }
  return out;
}

// tailsim sim's run of the same doublet (prescribed elevator, RK4 of at most 5 ms).
Histories fly_tailsim(const Flown& f, IceState ice, double flap, double duration, double out_dt) {
  std::vector<double> values;
  for (double d : kDoubletDeg) values.push_back(f.trim.elevator + d * units::kDegree);
  const simulator::AircraftInputs inputs{
      simulator::PitchInputMode::elevator,
      simulator::time_table("elevator", "rad", kDoubletTimes, values),
      simulator::time_table("aileron", "rad", {0.0}, {0.0}),
      simulator::time_table("rudder", "rad", {0.0}, {0.0}),
      simulator::time_table("thrust_coefficient", "1", {0.0}, {f.trim.thrust_coefficient})};
  const simulator::AircraftModel model(flying(), flying_setup(ice, flap), inputs);
  const simulator::AircraftState<double> x0 = model.steady_state(f.trim.body, f.trim.elevator);
  const std::vector<double> times =
      simulator::regular_time_base(0.0, out_dt, std::lround(duration / out_dt));
  const simulator::SimulationHistory<double> h =
      simulator::simulate(model, x0, std::span<const double>(times), 0.005);
  Histories out;
  for (const auto& o : h.outputs) {
    out.alpha.push_back(o.alpha);
    out.q.push_back(o.q);
    out.theta.push_back(o.theta);
    out.nz.push_back(o.nz);
    out.v.push_back(o.airspeed);
  }
  return out;
}

// RMS of the difference over the reference's peak-to-peak.
double rms_of_peak_to_peak(const std::vector<double>& test, const std::vector<double>& ref) {
  REQUIRE(test.size() == ref.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) sum += (test[i] - ref[i]) * (test[i] - ref[i]);
  const auto [lo, hi] = std::minmax_element(ref.begin(), ref.end());
  return std::sqrt(sum / static_cast<double>(ref.size())) / (*hi - *lo);
}

TEST_CASE("the exported aircraft flies a doublet as tailsim sim does") {
  const double duration = 20.0, out_dt = 0.01;
  struct Point {
    double kcas, flap;
    IceState ice;
  };
  for (const Point& p : {Point{100.0, 0.0, IceState::clean}, Point{80.0, 20.0, IceState::iced}}) {
    const double flap = p.flap * units::kDegree;
    INFO(p.kcas << " KCAS, flaps " << p.flap);
    const Flown f = trimmed(p.kcas, 5000.0, flap, p.ice);
    const Histories ref = fly_tailsim(f, p.ice, flap, duration, out_dt);
    const auto errors = [&](const Histories& h) {
      return std::vector<double>{
          rms_of_peak_to_peak(h.alpha, ref.alpha), rms_of_peak_to_peak(h.q, ref.q),
          rms_of_peak_to_peak(h.theta, ref.theta), rms_of_peak_to_peak(h.nz, ref.nz),
          rms_of_peak_to_peak(h.v, ref.v)};
    };
    const Histories h1 = fly_export(f, 0.001, duration, 10), h2 = fly_export(f, 0.002, duration, 5);
    const std::vector<double> at_1ms = errors(h1), at_2ms = errors(h2);
    // Richardson: 2 h(1 ms) - h(2 ms) removes the integration's first-order error; what is
    // left would be any difference between the exported model and tailsim's.
    const auto extrapolated = [](const std::vector<double>& a, const std::vector<double>& b) {
      std::vector<double> x;
      for (std::size_t k = 0; k < a.size(); ++k) x.push_back(2.0 * a[k] - b[k]);
      return x;
    };
    const std::vector<double> richardson = errors(
        {extrapolated(h1.alpha, h2.alpha), extrapolated(h1.q, h2.q),
         extrapolated(h1.theta, h2.theta), extrapolated(h1.nz, h2.nz), extrapolated(h1.v, h2.v)});
    const std::vector<double> steady = errors(fly_export(f, 0.001, duration, 10, false));
    for (std::size_t i = 0; i < at_1ms.size(); ++i) {
      INFO("channel " << i << " (alpha q theta nz V): 1 ms " << at_1ms[i] << ", 2 ms " << at_2ms[i]
                      << ", extrapolated " << richardson[i] << ", without the lag " << steady[i]);
      // The acceptance on real JSBSim: 0.05 % RMS of peak-to-peak at dt 1 ms (seen
      // here: 0.015-0.022 %, all of it the explicit Euler frames against tailsim's RK4).
      CHECK(at_1ms[i] < 5e-4);
      // That it is the integration only: halving dt halves it (seen 0.499), and without
      // the first-order term (Richardson) it is below 1e-6 (seen 2e-7..9e-7). A modelling
      // difference (a lag of another form, a stale input, a unit) would not shrink with dt.
      CHECK(at_1ms[i] / at_2ms[i] == Approx(0.5).margin(0.02));
      CHECK(richardson[i] < 5e-6);
      // The quasi-steady tail of the old export is off by more than 20 times as much.
      CHECK(steady[i] > 20.0 * at_1ms[i]);
    }
  }
}

TEST_CASE("the aircraft files: mass balance, thrust, inputs and initialization from the database") {
  const Flown f = trimmed(100.0, 5000.0, 0.0, IceState::clean);
  const std::vector<JsbsimFile> files =
      jsbsim_aircraft_files(flying(), {"1.2.3", std::string(64, 'a')}, f.point, "otter");
  REQUIRE(files.size() == 2);
  CHECK(files[0].name == "otter.xml");
  CHECK(files[1].name == "reset00.xml");
  const Document doc(files[0].text);
  CHECK(attribute(doc.root(), "name") == "otter");
  CHECK(attribute(doc.root(), "version") == "2.0");
  const AircraftMassProperties& m = *flying().mass_properties();
  const xmlNode* mb = child(doc.root(), "mass_balance");
  CHECK(attribute(mb, "negated_crossproduct_inertia") == "true");
  CHECK(std::stod(text_of(child(mb, "emptywt"))) == m.mass);
  CHECK(attribute(child(mb, "emptywt"), "unit") == "KG");
  CHECK(std::stod(text_of(child(mb, "ixx"))) == m.ixx);
  CHECK(std::stod(text_of(child(mb, "izz"))) == m.izz);
  CHECK(std::stod(text_of(child(mb, "ixz"))) == -m.ixz);  // JSBSim's negated convention
  const xmlNode* cg = child(mb, "location");
  CHECK(std::stod(text_of(child(cg, "x"))) == 5.2);  // station, aft positive
  CHECK(std::stod(text_of(child(cg, "z"))) == 1.1);  // waterline, up positive
  const xmlNode* metrics = child(doc.root(), "metrics");
  CHECK(std::stod(text_of(child(metrics, "wingarea"))) == flying().wing().area);
  for (const xmlNode* l : elements(metrics))
    if (name_of(l) == "location") CHECK(std::stod(text_of(child(l, "x"))) == 5.2);
  CHECK(elements(child(doc.root(), "ground_reactions")).size() == 3);
  // Elements JSBSim reads, in its load order: systems before the aerodynamics.
  std::vector<std::string> order;
  for (const xmlNode* n : elements(doc.root())) order.push_back(name_of(n));
  CHECK(order == std::vector<std::string>{"fileheader", "metrics", "mass_balance",
                                          "ground_reactions", "external_reactions", "system",
                                          "system", "aerodynamics"});
  // Thrust T = CT qbar S through the cg, along body x.
  Evaluator e(child(doc.root(), "aerodynamics"), {{"aero/qbar-psf", 40.0}});
  for (const xmlNode* n : elements(doc.root()))
    if (name_of(n) == "system") load_system(n, e);
  const xmlNode* force = child(child(doc.root(), "external_reactions"), "force");
  CHECK(attribute(force, "frame") == "BODY");
  const double s_ft2 = flying().wing().area / (units::kFoot * units::kFoot);
  CHECK(e.function(child(force, "function")) ==
        Approx(f.trim.thrust_coefficient * 40.0 * s_ft2).epsilon(1e-15));
  CHECK(std::stod(text_of(child(child(force, "location"), "x"))) == 5.2);
  // The inputs at the trim's values; the aerodynamics declares none of its own.
  CHECK(e.property("tailsim/elevator-trim-rad") == f.trim.elevator);
  CHECK(e.property("aero/tailsim/ice") == 0.0);
  for (const xmlNode* n : elements(child(doc.root(), "aerodynamics")))
    CHECK(name_of(n) != "property");
  const Document ic(files[1].text);
  CHECK(name_of(ic.root()) == "initialize");
  CHECK(std::stod(text_of(child(ic.root(), "ubody"))) == f.point.u);
  CHECK(std::stod(text_of(child(ic.root(), "theta"))) == f.point.theta);
  CHECK(std::stod(text_of(child(ic.root(), "altitude"))) == f.point.altitude);
  // Deterministic.
  CHECK(
      jsbsim_aircraft_files(flying(), {"1.2.3", std::string(64, 'a')}, f.point, "otter")[0].text ==
      files[0].text);
  // Labels that XML would refuse in a comment or element ("--", "<", "&"): still well-formed.
  const Document odd(
      jsbsim_aircraft_files(flying(), {"/tmp/a--b<&c.h5", ""}, f.point, "otter")[0].text);
  CHECK(text_of(child(child(odd.root(), "fileheader"), "version")) == "/tmp/a--b<&c.h5");
  // No mass properties, no aircraft.
  CHECK_THROWS_AS(jsbsim_aircraft_files(reference(), {"t", ""}, f.point, "x"), InputError);
}

TEST_CASE("the aircraft folder is written whole and replaced only when asked") {
  const Flown f = trimmed(100.0, 5000.0, 0.0, IceState::clean);
  const std::filesystem::path base =
      std::filesystem::temp_directory_path() / ("tailsim-jsbsim-" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  const std::filesystem::path dir = base / "otter";
  write_jsbsim_aircraft(dir, flying(), {"1", ""}, f.point, ExistingAircraft::refuse);
  CHECK(std::filesystem::is_regular_file(dir / "otter.xml"));
  CHECK(std::filesystem::is_regular_file(dir / "reset00.xml"));
  CHECK_THROWS_AS(
      write_jsbsim_aircraft(dir, flying(), {"2", ""}, f.point, ExistingAircraft::refuse),
      InputError);
  write_jsbsim_aircraft(dir, flying(), {"2", ""}, f.point, ExistingAircraft::replace);
  std::ifstream in(dir / "otter.xml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("(version 2,") != std::string::npos);
  // --force never replaces a folder that is not an earlier export.
  const std::filesystem::path other = base / "notes";
  std::filesystem::create_directories(other);
  std::ofstream(other / "keep.txt") << "mine";
  CHECK_THROWS_AS(
      write_jsbsim_aircraft(other, flying(), {"1", ""}, f.point, ExistingAircraft::replace),
      InputError);
  CHECK(std::filesystem::exists(other / "keep.txt"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& x : std::filesystem::directory_iterator(base)) ++entries;
  CHECK(entries == 2);  // no temporary folder left behind
  std::filesystem::remove_all(base);
}

}  // namespace

// The JSBSim export, read back with libxml2 (well-formedness) and evaluated by a small
// interpreter of the JSBSim function elements it uses (written here from the JSBSim
// manual's definitions: sum, product, difference, quotient, max, sin, cos, value,
// property, and 1-3-D tables with linear interpolation clamped at the ends). Checked
// against: every database table at every breakpoint (exact), the database's own
// multilinear lookup between breakpoints, and the simulator's build-up (aero_buildup.h).
#include "database_builder/jsbsim_export.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/units.h"
#include "simulator/aero_buildup.h"
#include "simulator/linear_database.h"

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
      if (name_of(e) == "function") functions_[attribute(e, "name")] = e;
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

 private:
  double function(const xmlNode* f) {
    for (const xmlNode* e : elements(f))
      if (name_of(e) != "description") return eval(e);
    throw std::runtime_error("empty function");
  }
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
      const auto lines = number_lines(text_of(d));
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
  std::map<std::string, const xmlNode*> axes_;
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
  for (const xmlNode* e : elements(doc.root())) {
    if (name_of(e) == "property") defined.insert(text_of(e));
    if (name_of(e) == "function" || name_of(e) == "axis") {
      uses(e, attribute(e, "name"));
      defined.insert(attribute(e, "name"));
    }
  }
  CHECK(defined.size() > 40);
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

TEST_CASE("forces and moments equal the simulator's build-up with quasi-steady downwash") {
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
    const double eps = db.downwash().epsilon(c.alpha, c.flap, c.ct, c.v);
    const auto sim = simulator::aero_buildup(db, f, s, k, eps);  // lag at its steady value

    const double qbar_psf = qbar / kLbf * kFt * kFt;
    const double s_ft2 = db.wing().area / (kFt * kFt);
    Evaluator e(doc.root(), {{"velocities/vt-fps", c.v / kFt},
                             {"aero/alpha-rad", c.alpha},
                             {"aero/beta-rad", c.beta},
                             {"velocities/p-aero-rad_sec", c.p},
                             {"velocities/q-aero-rad_sec", c.q},
                             {"velocities/r-aero-rad_sec", c.r},
                             {"aero/qbar-psf", qbar_psf},
                             {"forces/fbx-prop-lbs", c.ct * qbar_psf * s_ft2},
                             {"fcs/elevator-pos-rad", c.de},
                             {"fcs/left-aileron-pos-rad", c.da},
                             {"fcs/rudder-pos-rad", c.dr},
                             {"fcs/flap-pos-rad", c.flap},
                             {"aero/tailsim/ice", c.ice == IceState::iced ? 1.0 : 0.0}});
    // JSBSim's X excludes thrust (its propulsion model adds it).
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

}  // namespace

#include "database_builder/jsbsim_export.h"

#include <fmt/format.h>

#include <fstream>
#include <span>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::database_builder {
namespace {

constexpr double kFt = units::kFoot;
constexpr const char* kPrefix = "aero/tailsim/";
constexpr std::string_view kXmlDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

// Concatenation without `"literal" + std::string` (g++ 12 false -Wrestrict, PR105329).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (std::string_view p : parts) s.append(p);
  return s;
}

std::string num(double x) { return fmt::format("{:.17g}", x); }

std::string prop(std::string_view name) { return fmt::format("<property>{}</property>", name); }
std::string tailsim_prop(std::string_view name) { return prop(std::string(kPrefix).append(name)); }
std::string value(double x) { return fmt::format("<value>{}</value>", num(x)); }
std::string op(std::string_view tag, std::initializer_list<std::string> args) {
  std::string s = fmt::format("<{}>", tag);  // NOLINT
  for (const std::string& a : args) s += a;
  return s.append(fmt::format("</{}>", tag));
}

std::string function(std::string_view name, std::string_view description, const std::string& body) {
  return fmt::format(
      "  <function name=\"{}{}\">\n    <description>{}</description>\n    {}\n"
      "  </function>\n",
      kPrefix, name, description, body);
}

// A table's values restricted to the axes in `keep` (the others have one breakpoint, so
// index 0 along them), as a JSBSim expression.
struct Slice {
  std::vector<const Axis*> axes;  // varying axes, in table order
  std::vector<double> values;     // row-major over `axes`
};

std::string table_xml(const Slice& s) {
  const std::size_t rank = s.axes.size();
  if (rank == 0) return value(s.values.front());
  if (rank > 3) {
    // Sum over the last axis of hat_j(x_last) * slice_j: multilinear in x_last, clamped
    // at its ends, exactly as the database's interpolation with clamp.
    const Axis& last = *s.axes.back();
    const std::size_t n = last.breakpoints.size();
    std::string sum = "<sum>";
    for (std::size_t j = 0; j < n; ++j) {
      Slice sub;
      sub.axes.assign(s.axes.begin(), s.axes.end() - 1);
      for (std::size_t k = j; k < s.values.size(); k += n) sub.values.push_back(s.values[k]);
      std::string hat =
          cat({"<table><independentVar lookup=\"row\">", jsbsim_property_for_axis(last.name),
               "</independentVar><tableData>\n"});
      for (std::size_t k = 0; k < n; ++k)
        hat += fmt::format("      {} {}\n", num(last.breakpoints[k]), k == j ? 1 : 0);
      hat += "    </tableData></table>";
      sum += op("product", {hat, table_xml(sub)});
    }
    return sum.append("</sum>");
  }
  static constexpr const char* kLookup[] = {"row", "column", "table"};
  std::string t = "<table>\n";
  for (std::size_t i = 0; i < rank; ++i)
    t += fmt::format("      <independentVar lookup=\"{}\">{}</independentVar>\n", kLookup[i],
                     jsbsim_property_for_axis(s.axes[i]->name));
  const std::vector<double>& rows = s.axes[0]->breakpoints;
  const auto two_d = [&](std::size_t offset, std::string_view indent) {
    std::string d;
    if (rank == 1) {
      for (std::size_t r = 0; r < rows.size(); ++r)
        d += fmt::format("{}{} {}\n", indent, num(rows[r]), num(s.values[offset + r]));
      return d;
    }
    const std::vector<double>& cols = s.axes[1]->breakpoints;
    const std::size_t stride = rank == 3 ? s.axes[2]->breakpoints.size() : 1;
    d += std::string(indent) + std::string(24, ' ');
    for (double c : cols) d.append(" ").append(num(c));
    d += "\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      d += fmt::format("{}{}", indent, num(rows[r]));
      for (std::size_t c = 0; c < cols.size(); ++c)
        d.append(" ").append(num(s.values[offset + (r * cols.size() + c) * stride]));
      d += "\n";
    }
    return d;
  };
  if (rank < 3) {
    t += cat({"      <tableData>\n", two_d(0, "        "), "      </tableData>\n"});
  } else {
    const std::vector<double>& pages = s.axes[2]->breakpoints;
    for (std::size_t p = 0; p < pages.size(); ++p)
      t += cat({fmt::format("      <tableData breakPoint=\"{}\">\n", num(pages[p])),
                two_d(p, "        "), "      </tableData>\n"});
  }
  return t.append("    </table>");
}

std::string table_function(const AeroDatabase& db, std::string_view group,
                           const GriddedTable& table) {
  Slice s;
  const std::vector<Axis>& axes = table.grid().axes();
  const std::vector<std::size_t> shape = table.grid().shape();
  for (const Axis& a : axes)
    if (a.breakpoints.size() > 1) s.axes.push_back(&a);
  // Values at index 0 of every single-breakpoint axis: those axes contribute stride 0.
  std::vector<std::size_t> index(axes.size(), 0);
  for (std::size_t k = 0; k < table.values().size(); ++k) {
    std::size_t rest = k;
    bool on_slice = true;
    for (std::size_t i = axes.size(); i-- > 0;) {
      index[i] = rest % shape[i];
      rest /= shape[i];
      if (shape[i] == 1 && index[i] != 0) on_slice = false;
    }
    if (on_slice) s.values.push_back(table.values()[k]);
  }
  std::string description = fmt::format("{} [{}] ({}): database table /{}/{}", table.name(),
                                        table.unit(), table.description(), group, table.name());
  for (char& c : description)
    if (c == '<' || c == '>' || c == '&') c = ' ';
  // The table's validity envelope as a comment ("--" may not appear in one).
  const TableEnvelope* e = find_envelope(db.envelope(), fmt::format("/{}/{}", group, table.name()));
  const std::string envelope =
      jsbsim_comment_text(e ? envelope_summary(*e, table.grid()) : std::string("not recorded"));
  return fmt::format("  <!-- envelope of /{}/{}: {} -->\n", group, table.name(), envelope) +
         function(fmt::format("{}/{}", group, table.name()), description, table_xml(s));
}

// (1 - ice) clean + ice iced, ice = aero/tailsim/ice (0 clean, 1 iced).
std::string ice_blend(std::string_view clean, std::string_view iced) {
  return op("sum", {op("product",
                       {op("difference", {value(1.0), tailsim_prop("ice")}), tailsim_prop(clean)}),
                    op("product", {tailsim_prop("ice"), tailsim_prop(iced)})});
}

std::string axis(std::string_view name, std::string_view what, const std::string& body) {
  return fmt::format(
      "  <axis name=\"{}\">\n    <function name=\"aero/force/tailsim_{}\">\n"
      "      <description>{}</description>\n      {}\n    </function>\n  </axis>\n",
      name, name, what, body);
}

}  // namespace

std::string jsbsim_comment_text(std::string_view text) {
  std::string out(text);
  for (std::size_t at = out.find("--"); at != std::string::npos; at = out.find("--"))
    out.replace(at, 2, "- ");
  return out;
}

std::string jsbsim_property_for_axis(const std::string& axis_name) {
  if (axis_name == "alpha") return "aero/alpha-rad";
  if (axis_name == "flap") return "fcs/flap-pos-rad";
  if (axis_name == "thrust_coefficient") return std::string(kPrefix).append("thrust-coefficient");
  if (axis_name == "airspeed") return std::string(kPrefix).append("airspeed-mps");
  if (axis_name == "alpha_tail") return std::string(kPrefix).append("alpha-tail-rad");
  if (axis_name == "elevator") return "fcs/elevator-pos-rad";
  InputLocation where;
  where.channel = axis_name;
  throw InputError(std::move(where), "no JSBSim property for this table axis",
                   "extend jsbsim_property_for_axis (database_builder/jsbsim_export.cpp)");
}

std::string jsbsim_aerodynamics_element(const AeroDatabase& db, const JsbsimExportLabel& label,
                                        JsbsimInputs inputs) {
  const WingGeometry& w = db.wing();
  const TailGeometry& g = db.tail_geometry();
  const double s_ft2 = w.area / (kFt * kFt), b_ft = w.span / kFt, c_ft = w.chord / kFt;
  const double k = g.area / w.area;  // S_t / S
  std::string x;
  x += fmt::format(
      "<!-- JSBSim aerodynamics exported by tailsim from database '{}' (version {}, sha256 {}).\n"
      "     Equivalent to tailsim's build-up; see tailsim docs/jsbsim-export.md for what is\n"
      "     exact and what is left out. Requirements: the aerodynamic reference point must be\n"
      "     at the cg the database refers to; the <system> tailsim-downwash-lag (written with\n"
      "     this file) must be loaded: it holds the lagged downwash\n"
      "     aero/tailsim/downwash/epsilon-lagged-rad the tail sees. Inputs:\n"
      "     aero/tailsim/ice (0 clean, 1 iced) and aero/tailsim/thrust-coefficient\n"
      "     (CT = T / (qbar S)), both properties the user, a script or an FCS sets; this file\n"
      "     reads no propulsion property.\n"
      "     Geometry: S = {} ft^2, b = {} ft, cbar = {} ft, S_t = {} ft^2, l_t = {} ft,\n"
      "     c_t = {} ft, i_t = {} rad, S_e = {} ft^2, c_e = {} ft. -->\n",
      jsbsim_comment_text(db.identity().name), jsbsim_comment_text(label.version), label.sha256,
      num(s_ft2), num(b_ft), num(c_ft), num(g.area / (kFt * kFt)), num(g.arm / kFt),
      num(g.chord / kFt), num(g.incidence), num(g.elevator_area / (kFt * kFt)),
      num(g.elevator_chord / kFt));
  x += "<aerodynamics>\n\n";
  if (inputs == JsbsimInputs::declared_here) {
    x += "  <property value=\"0\">aero/tailsim/ice</property>\n";
    x += "  <property value=\"0\">aero/tailsim/thrust-coefficient</property>\n\n";
  }

  // Flight condition in the database's terms (SI, radians).
  const std::string v_guard =
      op("max", {tailsim_prop("airspeed-mps"), value(0.1)});  // no division by zero at rest
  x += function("airspeed-mps", "true airspeed, m/s",
                op("product", {prop("velocities/vt-fps"), value(kFt)}));
  const auto hat = [&](std::string_view rate, double length_m) {
    return op("quotient", {op("product", {prop(rate), value(0.5 * length_m)}), v_guard});
  };
  x += function("qhat", "q cbar / 2V", hat("velocities/q-aero-rad_sec", w.chord));
  x += function("phat", "p b / 2V", hat("velocities/p-aero-rad_sec", w.span));
  x += function("rhat", "r b / 2V", hat("velocities/r-aero-rad_sec", w.span));
  x += "\n";

  // The database tables that do not depend on the tail's angle of attack.
  const WingBodyTables& wb = db.wing_body();
  for (const GriddedTable* t : {&wb.cx, &wb.cz, &wb.cm, &wb.cz_q, &wb.cm_q, &wb.cm0_trim_bias})
    x += table_function(db, "wing_body", *t);
  x += table_function(db, "downwash", db.downwash().epsilon);
  x += table_function(db, "downwash", db.downwash().depsilon_dalpha);
  const LateralTables& l = db.lateral();
  for (const GriddedTable* t :
       {&l.cy_beta, &l.cy_p, &l.cy_r, &l.cy_aileron, &l.cy_rudder, &l.cl_beta, &l.cl_p, &l.cl_r,
        &l.cl_aileron, &l.cl_rudder, &l.cn_beta, &l.cn_p, &l.cn_r, &l.cn_aileron, &l.cn_rudder})
    x += table_function(db, "lateral", *t);
  x += "\n";

  // The tail at its local flow angle, with the lagged downwash of the <system>.
  x += function(
      "flow-rad", "a_l = alpha - epsilon_lag + q l_t / V, local flow angle at the tail",
      op("sum", {prop("aero/alpha-rad"),
                 op("product", {value(-1.0), tailsim_prop("downwash/epsilon-lagged-rad")}),
                 op("quotient",
                    {op("product", {prop("velocities/q-aero-rad_sec"), value(g.arm)}), v_guard})}));
  x += function("alpha-tail-rad", "alpha_t = a_l + i_t",
                op("sum", {tailsim_prop("flow-rad"), value(g.incidence)}));
  // Tail tables after alpha_t: every function is defined before it is referenced.
  for (IceState ice : {IceState::clean, IceState::iced}) {
    const TailTables& t = db.tail(ice);
    x += table_function(db, "eta_t", t.eta);
    const char* group = ice == IceState::clean ? "tail/clean" : "tail/iced";
    for (const GriddedTable* table : {&t.lift, &t.drag, &t.pitching_moment, &t.hinge_moment})
      x += table_function(db, group, *table);
  }
  x += function("tail/eta_t", "eta_t of the selected ice state",
                ice_blend("eta_t/eta_t_clean", "eta_t/eta_t_iced"));
  for (const char* c : {"CL_t", "CD_t", "Cm_t", "Ch_t"})
    x += function(fmt::format("tail/{}", c), "tail coefficient of the selected ice state",
                  ice_blend(fmt::format("tail/clean/{}", c), fmt::format("tail/iced/{}", c)));
  const std::string sin_f = op("sin", {tailsim_prop("flow-rad")});
  const std::string cos_f = op("cos", {tailsim_prop("flow-rad")});
  x += function(
      "tail/CX", "X_t / (qbar S) = eta k (CL_t sin a_l - CD_t cos a_l), k = S_t/S",
      op("product", {value(k), tailsim_prop("tail/eta_t"),
                     op("difference", {op("product", {tailsim_prop("tail/CL_t"), sin_f}),
                                       op("product", {tailsim_prop("tail/CD_t"), cos_f})})}));
  x += function("tail/CZ", "Z_t / (qbar S) = -eta k (CL_t cos a_l + CD_t sin a_l)",
                op("product", {value(-k), tailsim_prop("tail/eta_t"),
                               op("sum", {op("product", {tailsim_prop("tail/CL_t"), cos_f}),
                                          op("product", {tailsim_prop("tail/CD_t"), sin_f})})}));
  x += function("tail/Cm", "M_t / (qbar S cbar) = (l_t/cbar) CZ_t + eta k (c_t/cbar) Cm_t",
                op("sum", {op("product", {value(g.arm / w.chord), tailsim_prop("tail/CZ")}),
                           op("product", {value(k * g.chord / w.chord), tailsim_prop("tail/eta_t"),
                                          tailsim_prop("tail/Cm_t")})}));
  x += function("hinge-moment-ftlbf", "He = eta qbar S_e c_e Ch_t, ft lbf, TE down positive",
                op("product", {prop("aero/qbar-psf"),
                               value(g.elevator_area * g.elevator_chord / (kFt * kFt * kFt)),
                               tailsim_prop("tail/eta_t"), tailsim_prop("tail/Ch_t")}));
  x += "\n";

  const std::string qbar = prop("aero/qbar-psf"), area = value(s_ft2);
  const auto lateral = [&](std::string_view c) {
    const auto term = [&](std::string_view d, const std::string& var) {
      return op("product", {tailsim_prop(fmt::format("lateral/{}_{}", c, d)), var});
    };
    return op("sum", {term("beta", prop("aero/beta-rad")), term("p", tailsim_prop("phat")),
                      term("r", tailsim_prop("rhat")), term("da", prop("fcs/left-aileron-pos-rad")),
                      term("dr", prop("fcs/rudder-pos-rad"))});
  };
  x += axis("X", "body x force without thrust, lbf: qbar S (CX_wb + CX_t)",
            op("product", {qbar, area,
                           op("sum", {tailsim_prop("wing_body/CX_wb"), tailsim_prop("tail/CX")})}));
  x += axis("Y", "body y force, lbf", op("product", {qbar, area, lateral("CY")}));
  x += axis("Z", "body z force, lbf: qbar S (CZ_wb + CZq_wb qhat + CZ_t)",
            op("product",
               {qbar, area,
                op("sum", {tailsim_prop("wing_body/CZ_wb"),
                           op("product", {tailsim_prop("wing_body/CZq_wb"), tailsim_prop("qhat")}),
                           tailsim_prop("tail/CZ")})}));
  x += axis("ROLL", "rolling moment, ft lbf",
            op("product", {qbar, area, value(b_ft), lateral("Cl")}));
  x += axis("PITCH",
            "pitching moment about the cg, ft lbf: qbar S cbar (Cm_wb + Cmq_wb qhat + Cm_t)",
            op("product",
               {qbar, area, value(c_ft),
                op("sum", {tailsim_prop("wing_body/Cm_wb"),
                           op("product", {tailsim_prop("wing_body/Cmq_wb"), tailsim_prop("qhat")}),
                           tailsim_prop("tail/Cm")})}));
  x +=
      axis("YAW", "yawing moment, ft lbf", op("product", {qbar, area, value(b_ft), lateral("Cn")}));
  x += "\n</aerodynamics>\n";
  return x;
}

std::string jsbsim_aerodynamics_xml(const AeroDatabase& db, const JsbsimExportLabel& label) {
  return cat(
      {kXmlDeclaration, jsbsim_aerodynamics_element(db, label, JsbsimInputs::declared_here)});
}

std::string jsbsim_downwash_lag_element(const AeroDatabase& db) {
  const double l = db.tail_geometry().downwash_lag_length;
  const std::string lagged = tailsim_prop("downwash/epsilon-lagged-rad");
  const std::string eps = tailsim_prop("downwash/epsilon");
  std::string x = fmt::format(
      "<!-- tailsim's lagged downwash (simulator/downwash_lag.h), tau = l/V, l = {} m:\n"
      "       d eps_lag/dt = (2/tau) (eps - eps_lag) - (d eps/d alpha) (d alpha/dt).\n"
      "     JSBSim runs this system after Propagate and before Auxiliary and Aerodynamics, so\n"
      "     every value it reads (alpha, V, u, w, their accelerations, eps and d eps/d alpha\n"
      "     cached by the aerodynamics) is of the previous frame's state x[n-1]: the rate is\n"
      "     d eps_lag/dt at x[n-1], and eps_lag[n] = eps_lag[n-1] + dt * rate (explicit Euler,\n"
      "     in step with Propagate, which moved the rigid body to x[n] with the derivatives at\n"
      "     x[n-1]); the aerodynamics of frame n then use eps_lag[n]. With integration\n"
      "     suspended (simulation/dt = 0: RunIC, trim) eps_lag is set to the steady value\n"
      "     eps, as tailsim starts a run. It reads aero/tailsim/downwash/* of the\n"
      "     <aerodynamics>, which JSBSim loads after systems: late-bound (JSBSim 1.1 or later).\n"
      "-->\n"
      "<system name=\"tailsim-downwash-lag\">\n"
      "  <property value=\"0\">aero/tailsim/downwash/epsilon-lagged-rad</property>\n"
      "  <channel name=\"tailsim downwash lag\">\n",
      num(l));
  const auto fcs_function = [&](std::string_view name, std::string_view description,
                                const std::string& body) {
    x += fmt::format(
        "    <fcs_function name=\"{}{}\">\n      <function>\n        "
        "<description>{}</description>\n"
        "        {}\n      </function>\n    </fcs_function>\n",
        kPrefix, name, description, body);
  };
  if (l > 0.0) {
    const std::string u = prop("velocities/u-aero-fps"), w = prop("velocities/w-aero-fps");
    fcs_function(
        "downwash/alpha-rate-rad_sec",
        "d alpha/dt = (u dw/dt - w du/dt) / (u^2 + w^2), body axes, of the previous frame",
        op("quotient",
           {op("difference", {op("product", {u, prop("accelerations/wdot-ft_sec2")}),
                              op("product", {w, prop("accelerations/udot-ft_sec2")})}),
            op("max", {op("sum", {op("product", {u, u}), op("product", {w, w})}), value(1e-6)})}));
    fcs_function(
        "downwash/lag-rate-rad_sec",
        "d eps_lag/dt = 2 V/l (eps - eps_lag) - (d eps/d alpha) (d alpha/dt), previous frame",
        op("sum", {op("product", {value(2.0 * kFt / l), prop("velocities/vt-fps"),
                                  op("difference", {eps, lagged})}),
                   op("product", {value(-1.0), tailsim_prop("downwash/depsilon_dalpha"),
                                  tailsim_prop("downwash/alpha-rate-rad_sec")})}));
    fcs_function(
        "downwash/epsilon-lagged-rad",
        "eps_lag + dt d eps_lag/dt; eps (steady) while integration is suspended",
        op("ifthen",
           {op("gt", {prop("simulation/dt"), value(0.0)}),
            op("sum", {lagged, op("product", {prop("simulation/dt"),
                                              tailsim_prop("downwash/lag-rate-rad_sec")})}),
            eps}));
  } else {
    fcs_function("downwash/epsilon-lagged-rad", "no lag length: the quasi-steady downwash", eps);
  }
  x += "  </channel>\n</system>\n";
  return x;
}

std::string jsbsim_downwash_lag_xml(const AeroDatabase& db) {
  return cat({kXmlDeclaration, jsbsim_downwash_lag_element(db)});
}

std::filesystem::path jsbsim_downwash_lag_path(const std::filesystem::path& aerodynamics_file) {
  std::filesystem::path p = aerodynamics_file;
  p.replace_filename(p.stem().string() + "-downwash-lag.xml");
  return p;
}

namespace {
void write_text_atomically(const std::filesystem::path& out, const std::string& text,
                           Publish mode) {
  write_file_atomically(out, mode, [&text](const std::filesystem::path& temp) {
    std::ofstream f(temp, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (!f) {
      InputLocation where;
      where.file = temp.string();
      throw InputError(std::move(where), "cannot write the JSBSim file",
                       "check the free disk space and the output folder");
    }
  });
}
}  // namespace

void write_jsbsim_aerodynamics(const std::filesystem::path& out, const AeroDatabase& db,
                               const JsbsimExportLabel& label) {
  const std::string aero = jsbsim_aerodynamics_xml(db, label);
  const std::string system = jsbsim_downwash_lag_xml(db);
  // The system first: an aerodynamics file never appears without the lag it reads.
  write_text_atomically(jsbsim_downwash_lag_path(out), system, Publish::replace);
  write_text_atomically(out, aero, Publish::replace);
}

}  // namespace tailsim::database_builder

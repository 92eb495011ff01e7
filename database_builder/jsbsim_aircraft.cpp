#include "database_builder/jsbsim_aircraft.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <system_error>

#include "core/atomic_directory.h"
#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;

// Shortest text that reads back to the same double.
std::string num(double x) { return fmt::format("{}", x); }

// Text for an element or attribute value (&, <, >, " escaped).
std::string escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}
std::string commented(std::string_view text) { return jsbsim_comment_text(text); }

[[noreturn]] void fail(const std::string& file, const std::string& problem,
                       const std::string& fix) {
  InputLocation where;
  where.file = file;
  throw InputError(std::move(where), problem, fix);
}

std::string location(std::string_view name, double x, double y, double z, std::string_view indent) {
  const std::string attr = name.empty() ? std::string() : fmt::format(" name=\"{}\"", name);
  return fmt::format(
      "{0}<location{1} unit=\"M\">\n{0}  <x>{2}</x>\n{0}  <y>{3}</y>\n{0}  <z>{4}</z>\n"
      "{0}</location>\n",
      indent, attr, num(x), num(y), num(z));
}

// The point moments, cg and thrust refer to: the recorded cg, else the moment reference,
// else the origin (the three coincide, which is all JSBSim needs).
std::pair<double, double> reference_point(const AeroDatabase& db, const AircraftMassProperties& m) {
  if (m.cg) return {m.cg->station, m.cg->waterline};
  if (db.wing().moment_reference)
    return {db.wing().moment_reference->station, db.wing().moment_reference->waterline};
  return {0.0, 0.0};
}

std::string contact(std::string_view name, double x, double y, double z, double spring,
                    double damping) {
  return fmt::format(
      "    <contact type=\"STRUCTURE\" name=\"{}\">\n{}"
      "      <static_friction>0.8</static_friction>\n"
      "      <dynamic_friction>0.5</dynamic_friction>\n"
      "      <spring_coeff unit=\"N/M\">{}</spring_coeff>\n"
      "      <damping_coeff unit=\"N/M/SEC\">{}</damping_coeff>\n"
      "    </contact>\n",
      name, location("", x, y, z, "      "), num(spring), num(damping));
}

std::string aircraft_xml(const AeroDatabase& db, const JsbsimExportLabel& label,
                         const JsbsimTrimPoint& trim, const std::string& name,
                         const AircraftMassProperties& m) {
  const WingGeometry& w = db.wing();
  const TailGeometry& t = db.tail_geometry();
  const auto [x_cg, z_cg] = reference_point(db, m);
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += fmt::format(
      "<!-- JSBSim aircraft '{}' exported by tailsim from database '{}' (version {}, sha256 {}).\n"
      "     tailsim docs/jsbsim-export.md says how to fly it and what it leaves out. Start it\n"
      "     from reset00 ({}) without JSBSim's trim: the point is tailsim's trim.\n"
      "     Inputs: tailsim/elevator-delta-rad (added to the trim elevator),\n"
      "     aero/tailsim/thrust-coefficient, aero/tailsim/ice, tailsim/flap-rad,\n"
      "     fcs/left-aileron-pos-rad, fcs/rudder-pos-rad. -->\n",
      commented(name), commented(db.identity().name), commented(label.version), label.sha256,
      commented(trim.description));
  x += fmt::format("<fdm_config name=\"{}\" version=\"2.0\" release=\"BETA\">\n", escaped(name));
  x += fmt::format(
      "  <fileheader>\n    <author>tailsim db export</author>\n"
      "    <version>{}</version>\n"
      "    <description>tailsim database {} (sha256 {}); mass properties: {}</description>\n"
      "  </fileheader>\n\n",
      escaped(label.version), escaped(db.identity().name), label.sha256, escaped(m.source));

  x += "  <metrics>\n";
  x += fmt::format("    <wingarea unit=\"M2\">{}</wingarea>\n", num(w.area));
  x += fmt::format("    <wingspan unit=\"M\">{}</wingspan>\n", num(w.span));
  x += fmt::format("    <chord unit=\"M\">{}</chord>\n", num(w.chord));
  x += fmt::format("    <htailarea unit=\"M2\">{}</htailarea>\n", num(t.area));
  x += fmt::format("    <htailarm unit=\"M\">{}</htailarm>\n", num(t.arm));
  x += "    <vtailarea unit=\"M2\">0</vtailarea>\n    <vtailarm unit=\"M\">0</vtailarm>\n";
  for (const char* point : {"AERORP", "EYEPOINT", "VRP"})
    x += location(point, x_cg, 0.0, z_cg, "    ");
  x += "  </metrics>\n\n";

  // JSBSim's default (negated) convention: <ixz> is -integral(x z dm); tailsim's ixz is
  // +integral(x z dm) in the same body axes.
  x += "  <mass_balance negated_crossproduct_inertia=\"true\">\n";
  x += fmt::format("    <ixx unit=\"KG*M2\">{}</ixx>\n", num(m.ixx));
  x += fmt::format("    <iyy unit=\"KG*M2\">{}</iyy>\n", num(m.iyy));
  x += fmt::format("    <izz unit=\"KG*M2\">{}</izz>\n", num(m.izz));
  x += "    <ixy unit=\"KG*M2\">0</ixy>\n";
  x += fmt::format("    <ixz unit=\"KG*M2\">{}</ixz>\n", num(m.ixz == 0.0 ? 0.0 : -m.ixz));
  x += "    <iyz unit=\"KG*M2\">0</iyz>\n";
  x += fmt::format("    <emptywt unit=\"KG\">{}</emptywt>\n", num(m.mass));
  x += location("CG", x_cg, 0.0, z_cg, "    ");
  x += "  </mass_balance>\n\n";

  // Three contacts 2 m below the cg, each 5 cm deflection under a third of the weight,
  // damped at 0.5 of critical.
  const double k = m.mass * units::kStandardGravity / 3.0 / 0.05;
  const double c = 2.0 * 0.5 * std::sqrt(k * m.mass / 3.0);
  const double below = z_cg - 2.0, half_span = 0.25 * w.span;
  x += "  <ground_reactions>\n";
  x += contact("NOSE", x_cg - 3.0, 0.0, below, k, c);
  x += contact("LEFT_MAIN", x_cg + 0.5, -half_span, below, k, c);
  x += contact("RIGHT_MAIN", x_cg + 0.5, half_span, below, k, c);
  x += "  </ground_reactions>\n\n";

  const double s_ft2 = w.area / (units::kFoot * units::kFoot);
  x += fmt::format(
      "  <external_reactions>\n"
      "    <!-- tailsim's thrust: T = CT qbar S along body x through the cg, lbf -->\n"
      "    <force name=\"tailsim-thrust\" frame=\"BODY\">\n"
      "      <function>\n        <product><property>aero/qbar-psf</property><value>{}</value>"
      "<property>aero/tailsim/thrust-coefficient</property></product>\n      </function>\n"
      "{}"
      "      <direction>\n        <x>1</x>\n        <y>0</y>\n        <z>0</z>\n      "
      "</direction>\n"
      "    </force>\n  </external_reactions>\n\n",
      num(s_ft2), location("", x_cg, 0.0, z_cg, "      "));

  x += fmt::format(
      "  <!-- The inputs, at the trim point's values. -->\n"
      "  <system name=\"tailsim-inputs\">\n"
      "    <property value=\"{}\">aero/tailsim/ice</property>\n"
      "    <property value=\"{}\">aero/tailsim/thrust-coefficient</property>\n"
      "    <property value=\"{}\">tailsim/elevator-trim-rad</property>\n"
      "    <property value=\"0\">tailsim/elevator-delta-rad</property>\n"
      "    <property value=\"{}\">tailsim/flap-rad</property>\n"
      "    <channel name=\"tailsim surfaces\">\n"
      "      <fcs_function name=\"tailsim/elevator-rad\">\n"
      "        <function><sum><property>tailsim/elevator-trim-rad</property>"
      "<property>tailsim/elevator-delta-rad</property></sum></function>\n"
      "        <output>fcs/elevator-pos-rad</output>\n"
      "      </fcs_function>\n"
      "      <fcs_function name=\"tailsim/flap-pos-rad\">\n"
      "        <function><property>tailsim/flap-rad</property></function>\n"
      "        <output>fcs/flap-pos-rad</output>\n"
      "      </fcs_function>\n"
      "    </channel>\n"
      "  </system>\n\n",
      trim.ice == IceState::iced ? 1 : 0, num(trim.thrust_coefficient), num(trim.elevator),
      num(trim.flap));

  x += jsbsim_downwash_lag_element(db);
  x += "\n";
  x += jsbsim_aerodynamics_element(db, label, JsbsimInputs::declared_elsewhere);
  x += "\n</fdm_config>\n";
  return x;
}

std::string initialization_xml(const JsbsimTrimPoint& t) {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- tailsim trim: {} -->\n"
      "<initialize name=\"reset00\">\n"
      "  <ubody unit=\"M/SEC\">{}</ubody>\n"
      "  <vbody unit=\"M/SEC\">0</vbody>\n"
      "  <wbody unit=\"M/SEC\">{}</wbody>\n"
      "  <phi unit=\"RAD\">0</phi>\n"
      "  <theta unit=\"RAD\">{}</theta>\n"
      "  <psi unit=\"RAD\">0</psi>\n"
      "  <latitude unit=\"DEG\">0</latitude>\n"
      "  <longitude unit=\"DEG\">0</longitude>\n"
      "  <altitude unit=\"M\">{}</altitude>\n"
      "</initialize>\n",
      commented(t.description), num(t.u), num(t.w), num(t.theta), num(t.altitude));
}

void write_files(const fs::path& folder, const std::vector<JsbsimFile>& files) {
  for (const JsbsimFile& f : files) {
    const fs::path file = folder / f.name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << f.text;
    out.close();
    if (!out)
      fail(file.string(), "cannot write the JSBSim file",
           "check the free disk space of the output folder");
  }
}

}  // namespace

std::vector<JsbsimFile> jsbsim_aircraft_files(const AeroDatabase& db,
                                              const JsbsimExportLabel& label,
                                              const JsbsimTrimPoint& trim,
                                              const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    fail(name, "not a name for a JSBSim aircraft folder",
         "give --jsbsim-aircraft a folder path whose last part names the aircraft");
  if (!db.mass_properties())
    fail(label.version, "the database records no mass properties for the JSBSim mass_balance",
         "build the database from a campaign with a [mass_properties] table "
         "(docs/aero-database.md)");
  return {{name + ".xml", aircraft_xml(db, label, trim, name, *db.mass_properties())},
          {"reset00.xml", initialization_xml(trim)}};
}

void write_jsbsim_aircraft(const fs::path& dir, const AeroDatabase& db,
                           const JsbsimExportLabel& label, const JsbsimTrimPoint& trim,
                           ExistingAircraft existing) {
  const fs::path target = dir.has_filename() ? dir : dir.parent_path();
  const std::string name = target.filename().string();
  const std::vector<JsbsimFile> files = jsbsim_aircraft_files(db, label, trim, name);
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(target, ec));
  if (!exists) {
    write_directory_atomically(target, [&](const fs::path& temp) { write_files(temp, files); });
    return;
  }
  if (existing == ExistingAircraft::refuse)
    fail(target.string(), "the JSBSim aircraft folder exists already",
         "remove it, choose another folder, or give --force to replace an earlier export");
  if (!fs::is_directory(fs::symlink_status(target, ec)) ||
      !fs::is_regular_file(target / (name + ".xml"), ec))
    fail(target.string(), "--force replaces only an earlier aircraft export",
         "this path is not a folder holding " + name + ".xml; remove it or choose another");
  // The new folder complete beside the old one, then two renames: at every moment `target`
  // is either the old export or the new one.
  const std::string pid = std::to_string(::getpid());
  const fs::path fresh = target.parent_path() / ("." + name + ".new." + pid);
  const fs::path old = target.parent_path() / ("." + name + ".old." + pid);
  fs::remove_all(fresh, ec);
  write_directory_atomically(fresh, [&](const fs::path& temp) { write_files(temp, files); });
  fs::rename(target, old, ec);
  if (ec) {
    fs::remove_all(fresh, ec);
    fail(target.string(), "cannot move the earlier export aside", "check the folder's permissions");
  }
  fs::rename(fresh, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::rename(old, target, ignored);
    fs::remove_all(fresh, ignored);
    fail(target.string(), "cannot put the new export in place", "check the folder's permissions");
  }
  fs::remove_all(old, ec);
}

}  // namespace tailsim::database_builder

#include "core/aero_database.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/mass_properties_hdf5.h"
#include "core/table_hdf5.h"

namespace tailsim {
namespace {

struct AxisSpec {
  std::string_view name;
  std::string_view unit;
};
constexpr AxisSpec kAlpha{"alpha", "rad"};
constexpr AxisSpec kFlap{"flap", "rad"};
constexpr AxisSpec kThrust{"thrust_coefficient", "1"};
constexpr AxisSpec kAlphaTail{"alpha_tail", "rad"};
constexpr AxisSpec kElevator{"elevator", "rad"};
constexpr AxisSpec kAirspeed{"airspeed", "m/s"};
constexpr std::array kConfig{kAlpha, kFlap, kThrust};
constexpr std::array kAlphaFlap{kAlpha, kFlap};
constexpr std::array kTail{kAlphaTail, kElevator};
constexpr std::array kFlapThrust{kFlap, kThrust};
constexpr std::array kDownwash{kAlpha, kFlap, kThrust, kAirspeed};

std::string join(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (std::string_view p : parts) s.append(p);
  return s;
}

std::string axis_list(std::span<const AxisSpec> axes) {
  std::string s("(");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (i > 0) s.append(", ");
    s.append(axes[i].name).append(" [").append(axes[i].unit).append("]");
  }
  return s.append(")");
}

InputError table_error(std::string_view path, std::string problem, std::string fix) {
  InputLocation where;
  where.channel = std::string(path);
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

/// The schema's rules for one table: its name, value unit and axes (names, units, order).
void check(const GriddedTable& t, std::string_view group, std::string_view name,
           std::string_view unit, std::span<const AxisSpec> axes) {
  const std::string path = join({group, "/", name});
  const std::string fix = join({"build ", path, " as '", name, "' [", unit, "] over ",
                                axis_list(axes), " (docs/aero-database.md)"});
  if (t.name() != name) throw table_error(path, join({"the table is named '", t.name(), "'"}), fix);
  if (t.unit() != unit)
    throw table_error(path, join({"values are in '", t.unit(), "', the schema says '", unit, "'"}),
                      fix);
  const std::vector<Axis>& got = t.grid().axes();
  if (got.size() != axes.size())
    throw table_error(path,
                      join({"the table has ", std::to_string(got.size()), " axes, the schema ",
                            std::to_string(axes.size())}),
                      fix);
  for (std::size_t i = 0; i < axes.size(); ++i)
    if (got[i].name != axes[i].name || got[i].unit != axes[i].unit)
      throw table_error(
          path,
          join({"axis ", std::to_string(i + 1), " is '", got[i].name, "' [", got[i].unit,
                "], the schema says '", axes[i].name, "' [", axes[i].unit, "]"}),
          fix);
}

void check_tail(const TailTables& t, std::string_view ice) {
  const std::string group = join({"/tail/", ice});
  check(t.lift, group, "CL_t", "1", kTail);
  check(t.drag, group, "CD_t", "1", kTail);
  check(t.pitching_moment, group, "Cm_t", "1", kTail);
  check(t.hinge_moment, group, "Ch_t", "1", kTail);
  check(t.eta, "/eta_t", join({"eta_t_", ice}), "1", kFlapThrust);
}

// The lateral tables in file order with their names.
auto lateral_entries(const LateralTables& l) {
  return std::array<std::pair<const GriddedTable*, std::string_view>, 15>{
      {{&l.cy_beta, "CY_beta"},
       {&l.cy_p, "CY_p"},
       {&l.cy_r, "CY_r"},
       {&l.cy_aileron, "CY_da"},
       {&l.cy_rudder, "CY_dr"},
       {&l.cl_beta, "Cl_beta"},
       {&l.cl_p, "Cl_p"},
       {&l.cl_r, "Cl_r"},
       {&l.cl_aileron, "Cl_da"},
       {&l.cl_rudder, "Cl_dr"},
       {&l.cn_beta, "Cn_beta"},
       {&l.cn_p, "Cn_p"},
       {&l.cn_r, "Cn_r"},
       {&l.cn_aileron, "Cn_da"},
       {&l.cn_rudder, "Cn_dr"}}};
}

// Geometry as root attributes: key, member.
template <class Wing, class Tail>
auto geometry_entries(Wing& w, Tail& t) {
  return std::array<std::pair<std::string_view, decltype(&w.area)>, 11>{
      {{"wing_area", &w.area},
       {"wing_span", &w.span},
       {"wing_chord", &w.chord},
       {"tail_area", &t.area},
       {"tail_span", &t.span},
       {"tail_chord", &t.chord},
       {"tail_arm", &t.arm},
       {"tail_incidence", &t.incidence},
       {"elevator_area", &t.elevator_area},
       {"elevator_chord", &t.elevator_chord},
       {"downwash_lag_length", &t.downwash_lag_length}}};
}

void check_geometry(const WingGeometry& w, const TailGeometry& t) {
  for (const auto& [key, value] : geometry_entries(w, t)) {
    const std::string path = join({"/@", key});
    const bool area = key == "tail_area" || key == "elevator_area";
    const bool angle = key == "tail_incidence";
    if (!std::isfinite(*value) || (!angle && !area && !(*value > 0.0)) || (area && *value < 0.0))
      throw table_error(path,
                        join({key, " = ", std::to_string(*value), " is not ",
                              angle  ? "finite"
                              : area ? "finite and >= 0"
                                     : "finite and > 0"}),
                        "give the geometry in SI units (m, m^2, rad)");
  }
  if (const auto& r = w.moment_reference;
      r && !(std::isfinite(r->station) && std::isfinite(r->waterline)))
    throw table_error("/@moment_reference_station", "the moment reference point is not finite",
                      "give its fuselage station and waterline in m");
}

int major_version(std::string_view version) {
  int major = -1;
  const auto [end, ec] = std::from_chars(version.data(), version.data() + version.size(), major);
  if (ec != std::errc() || end == version.data() ||
      (end != version.data() + version.size() && *end != '.'))
    return -1;
  return major;
}

// Whether sub's axes are grid's (equal, policies included) in the same order, some of
// grid's left out. Axis names are unique in a grid, so the first match is the only one.
bool axes_within(const TableGrid& sub, const TableGrid& grid) {
  std::size_t k = 0;
  for (const Axis& a : grid.axes())
    if (k < sub.rank() && sub.axes()[k] == a) ++k;
  return k == sub.rank();
}

}  // namespace

std::string_view to_string(DatabaseKind kind) {
  switch (kind) {
    case DatabaseKind::reference: return "reference";
    case DatabaseKind::candidate: return "candidate";
    case DatabaseKind::published: return "published";
  }
  return "candidate";
}

std::optional<DatabaseKind> parse_database_kind(std::string_view text) {
  for (DatabaseKind k : {DatabaseKind::reference, DatabaseKind::candidate, DatabaseKind::published})
    if (text == to_string(k)) return k;
  return std::nullopt;
}

AeroDatabase::AeroDatabase(DatabaseIdentity identity, WingGeometry wing, TailGeometry tail,
                           WingBodyTables wing_body, TailTables tail_clean, TailTables tail_iced,
                           DownwashTables downwash, LateralTables lateral,
                           DatabaseEnvelope envelope,
                           std::optional<AircraftMassProperties> mass_properties)
    : identity_(std::move(identity)),
      wing_(wing),
      tail_(tail),
      wing_body_(std::move(wing_body)),
      tail_clean_(std::move(tail_clean)),
      tail_iced_(std::move(tail_iced)),
      downwash_(std::move(downwash)),
      lateral_(std::move(lateral)),
      envelope_(std::move(envelope)),
      mass_properties_(std::move(mass_properties)) {
  check_geometry(wing_, tail_);
  if (mass_properties_) check_mass_properties(*mass_properties_);
  check(wing_body_.cx, "/wing_body", "CX_wb", "1", kConfig);
  check(wing_body_.cz, "/wing_body", "CZ_wb", "1", kConfig);
  check(wing_body_.cm, "/wing_body", "Cm_wb", "1", kConfig);
  check(wing_body_.cz_q, "/wing_body", "CZq_wb", "1/rad", kAlphaFlap);
  check(wing_body_.cm_q, "/wing_body", "Cmq_wb", "1/rad", kAlphaFlap);
  check(wing_body_.cm0_trim_bias, "/wing_body", "Cm0_trim_bias", "1", kConfig);
  check_tail(tail_clean_, "clean");
  check_tail(tail_iced_, "iced");
  check(downwash_.epsilon, "/downwash", "epsilon", "rad", kDownwash);
  check(downwash_.depsilon_dalpha, "/downwash", "depsilon_dalpha", "1", kDownwash);
  for (const auto& [table, name] : lateral_entries(lateral_))
    check(*table, "/lateral", name, "1/rad", kAlphaFlap);

  const auto same = [](const GriddedTable& first, std::initializer_list<const GriddedTable*> rest) {
    return std::ranges::all_of(rest,
                               [&](const GriddedTable* t) { return t->grid() == first.grid(); });
  };
  const auto tail_shared = [&](const TailTables& t) {
    return same(t.lift, {&t.drag, &t.pitching_moment, &t.hinge_moment});
  };
  const LateralTables& l = lateral_;
  shared_.wing_body = same(wing_body_.cx, {&wing_body_.cz, &wing_body_.cm});
  shared_.wing_body_rates = same(wing_body_.cz_q, {&wing_body_.cm_q});
  shared_.lateral = std::ranges::all_of(lateral_entries(l), [&](const auto& entry) {
    return entry.first->grid() == l.cy_beta.grid();
  });
  shared_.rates_and_lateral =
      shared_.wing_body_rates && shared_.lateral && same(wing_body_.cz_q, {&l.cy_beta});
  shared_.tail_clean = tail_shared(tail_clean_);
  shared_.tail_iced = tail_shared(tail_iced_);
  shared_.downwash = same(downwash_.epsilon, {&downwash_.depsilon_dalpha});
  const TableGrid& config = wing_body_.cx.grid();
  const auto eta_held = [&](const TailTables& t) {
    return t.eta.grid().size() == 1 && axes_within(t.eta.grid(), config);
  };
  shared_.eta_held_clean = eta_held(tail_clean_);
  shared_.eta_held_iced = eta_held(tail_iced_);

  const auto tables = database_tables(*this);
  for (const auto& recorded : envelope_) {
    const std::string& path = recorded.first;
    const TableEnvelope& envelope_of = recorded.second;
    const auto t = std::find_if(tables.begin(), tables.end(),
                                [&](const auto& entry) { return entry.first == path; });
    if (t == tables.end())
      throw table_error(path, "an envelope is recorded for a table the schema has not",
                        "record envelopes under the tables' paths, e.g. /wing_body/CX_wb");
    check_envelope(envelope_of, *t->second, path);
  }
}

std::vector<std::pair<std::string, const GriddedTable*>> database_tables(const AeroDatabase& db) {
  std::vector<std::pair<std::string, const GriddedTable*>> out;
  const WingBodyTables& wb = db.wing_body();
  for (const GriddedTable* t : {&wb.cx, &wb.cz, &wb.cm, &wb.cz_q, &wb.cm_q, &wb.cm0_trim_bias})
    out.emplace_back(join({"/wing_body/", t->name()}), t);
  for (IceState ice : {IceState::clean, IceState::iced}) {
    const TailTables& t = db.tail(ice);
    const std::string group = ice == IceState::clean ? "/tail/clean/" : "/tail/iced/";
    for (const GriddedTable* table : {&t.lift, &t.drag, &t.pitching_moment, &t.hinge_moment})
      out.emplace_back(join({group, table->name()}), table);
    out.emplace_back(join({"/eta_t/", t.eta.name()}), &t.eta);
  }
  out.emplace_back("/downwash/epsilon", &db.downwash().epsilon);
  out.emplace_back("/downwash/depsilon_dalpha", &db.downwash().depsilon_dalpha);
  for (const auto& [table, name] : lateral_entries(db.lateral()))
    out.emplace_back(join({"/lateral/", name}), table);
  return out;
}

void write_aero_database(const std::filesystem::path& path, const AeroDatabase& db, Publish mode) {
  write_aero_database(path, db, mode, {});
}

void write_aero_database(const std::filesystem::path& path, const AeroDatabase& db, Publish mode,
                         const ProvenanceAttributes& provenance) {
  write_aero_database(path, db, mode, provenance, [](const hdf5::Group&) {});
}

void write_aero_database(const std::filesystem::path& path, const AeroDatabase& db, Publish mode,
                         const ProvenanceAttributes& provenance,
                         const std::function<void(const hdf5::Group& root)>& extra) {
  hdf5::write_file(path, mode, [&db, &provenance, &extra](const hdf5::Group& root) {
    if (!provenance.empty()) {
      const hdf5::Group g = root.create_group("provenance");
      for (const auto& [key, value] : provenance) g.write_string_attribute(key, value);
    }
    root.write_string_attribute("schema", kAeroDatabaseSchema);
    root.write_string_attribute("version", kAeroDatabaseVersion);
    const DatabaseIdentity& id = db.identity();
    root.write_string_attribute("name", id.name);
    root.write_string_attribute("description", id.description);
    root.write_string_attribute("kind", to_string(id.kind));
    root.write_string_attribute("source_notes", id.source_notes);
    for (const auto& [key, value] : geometry_entries(db.wing(), db.tail_geometry()))
      root.write_double_attribute(key, *value);
    if (const auto& r = db.wing().moment_reference) {
      root.write_double_attribute("moment_reference_station", r->station);
      root.write_double_attribute("moment_reference_waterline", r->waterline);
    }
    if (const auto& m = db.mass_properties()) write_mass_properties(root, *m);

    const WingBodyTables& wb = db.wing_body();
    const hdf5::Group g_wb = root.create_group("wing_body");
    for (const GriddedTable* t : {&wb.cx, &wb.cz, &wb.cm, &wb.cz_q, &wb.cm_q, &wb.cm0_trim_bias})
      write_table(g_wb, *t);
    const hdf5::Group g_eta = root.create_group("eta_t");
    for (IceState ice : {IceState::clean, IceState::iced}) {
      const TailTables& t = db.tail(ice);
      const hdf5::Group g = root.create_group(ice == IceState::clean ? "tail/clean" : "tail/iced");
      for (const GriddedTable* table : {&t.lift, &t.drag, &t.pitching_moment, &t.hinge_moment})
        write_table(g, *table);
      write_table(g_eta, t.eta);
    }
    const hdf5::Group g_dw = root.create_group("downwash");
    write_table(g_dw, db.downwash().epsilon);
    write_table(g_dw, db.downwash().depsilon_dalpha);
    const hdf5::Group g_lat = root.create_group("lateral");
    for (const auto& [table, name] : lateral_entries(db.lateral())) write_table(g_lat, *table);
    for (const auto& [path, table] : database_tables(db))
      if (const TableEnvelope* e = find_envelope(db.envelope(), path))
        write_table_envelope(root.open_dataset(path.substr(1)), *e, table->grid());
    extra(root);
  });
}

AeroDatabase read_aero_database(const std::filesystem::path& path) {
  const hdf5::File file = hdf5::File::open(path);
  const hdf5::Group root = file.root();
  const std::string schema =
      root.has_attribute("schema") ? root.read_string_attribute("schema") : std::string();
  if (schema != kAeroDatabaseSchema)
    throw root.error(join({"not a tailsim aerodynamic database (schema '", schema, "', expected '",
                           kAeroDatabaseSchema, "')"}),
                     "give a file written by the tailsim database builder");
  const std::string version = root.read_string_attribute("version");
  if (major_version(version) != major_version(kAeroDatabaseVersion))
    throw root.error(
        join({"database schema version '", version, "' is not readable by this tailsim (",
              "it reads major version 1, i.e. 1.x)"}),
        "use the tailsim version that wrote the file, or rebuild the database");

  DatabaseIdentity id;
  id.name = root.read_string_attribute("name");
  id.description = root.read_string_attribute("description");
  const std::string kind = root.read_string_attribute("kind");
  const std::optional<DatabaseKind> parsed = parse_database_kind(kind);
  if (!parsed)
    throw root.error(join({"unknown database kind '", kind, "'"}),
                     "use reference, candidate or published");
  id.kind = *parsed;
  id.source_notes = root.read_string_attribute("source_notes");
  WingGeometry wing;
  TailGeometry tail;
  for (const auto& [key, value] : geometry_entries(wing, tail))
    *value = root.read_double_attribute(key);
  if (root.has_attribute("moment_reference_station"))
    wing.moment_reference =
        MomentReference{root.read_double_attribute("moment_reference_station"),
                        root.read_double_attribute("moment_reference_waterline")};
  std::optional<AircraftMassProperties> mass = read_mass_properties(root);

  const auto tables = [&root](std::string_view group) {
    hdf5::Group g = root.open_group(group);
    return [g = std::move(g)](std::string_view name) { return read_table(g, name); };
  };
  const auto wb = tables("wing_body");
  WingBodyTables wing_body{wb("CX_wb"),  wb("CZ_wb"),  wb("Cm_wb"),
                           wb("CZq_wb"), wb("Cmq_wb"), wb("Cm0_trim_bias")};
  const auto eta = tables("eta_t");
  const auto tail_tables = [&](std::string_view ice) {
    const auto t = tables(join({"tail/", ice}));
    return TailTables{t("CL_t"), t("CD_t"), t("Cm_t"), t("Ch_t"), eta(join({"eta_t_", ice}))};
  };
  TailTables clean = tail_tables("clean");
  TailTables iced = tail_tables("iced");
  const auto dw = tables("downwash");
  DownwashTables downwash{dw("epsilon"), dw("depsilon_dalpha")};
  const auto lat = tables("lateral");
  LateralTables lateral{lat("CY_beta"), lat("CY_p"), lat("CY_r"), lat("CY_da"), lat("CY_dr"),
                        lat("Cl_beta"), lat("Cl_p"), lat("Cl_r"), lat("Cl_da"), lat("Cl_dr"),
                        lat("Cn_beta"), lat("Cn_p"), lat("Cn_r"), lat("Cn_da"), lat("Cn_dr")};
  try {
    AeroDatabase db(std::move(id), wing, tail, std::move(wing_body), std::move(clean),
                    std::move(iced), std::move(downwash), std::move(lateral));
    // The envelopes where recorded (files written before them have none).
    DatabaseEnvelope envelope;
    for (const auto& [path, table] : database_tables(db))
      if (std::optional<TableEnvelope> e = read_table_envelope(root.open_dataset(path.substr(1))))
        envelope.emplace_back(path, std::move(*e));
    if (envelope.empty() && !mass) return db;
    return AeroDatabase(db.identity(), db.wing(), db.tail_geometry(), db.wing_body(),
                        db.tail(IceState::clean), db.tail(IceState::iced), db.downwash(),
                        db.lateral(), std::move(envelope), std::move(mass));
  } catch (const InputError& e) {
    throw e.in_file(file.name());
  }
}

}  // namespace tailsim

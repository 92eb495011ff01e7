#include "workflows/pipeline_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "core/units.h"
#include "database_builder/estimated_totals.h"
#include "report/figure.h"
#include "report/html_report.h"
#include "simulator/batch.h"
#include "synthetic/builtin_reference.h"
#include "workflows/channel_display.h"
#include "workflows/maneuver_replay.h"

namespace tailsim::workflows {
namespace {

namespace fs = std::filesystem;
using database_builder::TotalsAtAlpha;
using report::Figure;
using report::Series;
using report::SeriesStyle;
using units::kDegree;

// The report in the order it is written; figures are rendered (in parallel) before the
// HTML embeds them.
class Document {
 public:
  explicit Document(fs::path figures) : figures_(std::move(figures)) {}

  void heading(std::string text, int level = 2) {
    ops_.push_back([=](report::HtmlReport& r) { r.heading(text, level); });
  }
  void paragraph(std::string text) {
    ops_.push_back([=](report::HtmlReport& r) { r.paragraph(text); });
  }
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
    if (rows.empty()) return;
    ops_.push_back(
        [h = std::move(header), r = std::move(rows)](report::HtmlReport& out) { out.table(h, r); });
  }
  void cell_table(std::vector<std::string> header, std::vector<std::vector<report::Cell>> rows) {
    if (rows.empty()) return;
    ops_.push_back([h = std::move(header), r = std::move(rows)](report::HtmlReport& out) {
      out.cell_table(h, r);
    });
  }
  void banner(bool passed, std::string headline, std::vector<std::string> lines) {
    ops_.push_back([=](report::HtmlReport& r) { r.banner(passed, headline, lines); });
  }
  void contents() {
    ops_.push_back([](report::HtmlReport& r) { r.contents(); });
  }
  void begin_details(std::string summary) {
    ops_.push_back([=](report::HtmlReport& r) { r.begin_details(summary); });
  }
  void end_details() {
    ops_.push_back([](report::HtmlReport& r) { r.end_details(); });
  }
  void figure(Figure f, const std::string& name, std::string caption) {
    if (f.series.empty()) return;
    // PNG: the report holds some 200 dense figures, which a browser decodes as PNG in a
    // third of the time it lays them out as SVG documents (docs/pipeline.md "Report").
    const fs::path file = figures_ / (name + ".png");
    pending_.emplace_back(std::move(f), file);
    ops_.push_back([=](report::HtmlReport& r) { r.figure(file, caption); });
  }

  void write(const std::string& title, const fs::path& html, unsigned threads) const {
    fs::create_directories(figures_);
    simulator::parallel_map(
        pending_.size(),
        [&](std::size_t i) {
          report::render_figure(pending_[i].first, pending_[i].second);
          return 0;
        },
        threads);
    report::HtmlReport r(title, html.parent_path());
    for (const auto& op : ops_) op(r);
    r.write(html);
  }

 private:
  fs::path figures_;
  std::vector<std::pair<Figure, fs::path>> pending_;
  std::vector<std::function<void(report::HtmlReport&)>> ops_;
};

std::string g4(double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : "—"; }
std::string f3(double x) { return std::isfinite(x) ? fmt::format("{:.3f}", x) : "—"; }

// A file-name-safe version of `text`.
std::string slug(const std::string& text) {
  std::string out;
  for (const char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

// Display scale and unit of a maneuver channel (SI inside).
std::pair<double, const char*> display(const std::string& channel) {
  const DisplayUnit d = display_unit(channel);
  return {d.scale, d.unit};
}

// The NASA output-error models' outputs: angles in rad, rates in rad/s, accelerations in g.
std::pair<double, const char*> nasa_display(const std::string& output) {
  if (output == "ay" || output == "az" || output == "ax") return {1.0, "g"};
  return display(output);
}

// Heat-map shade of a Theil U against its limit: well inside, within 20 % of it, over it.
std::string shade(double u, std::optional<double> limit) {
  if (!std::isfinite(u) || !limit) return "muted";
  if (u > *limit) return "bad";
  return u > 0.8 * *limit ? "near" : "good";
}

std::vector<double> scaled(std::span<const double> x, double k) {
  std::vector<double> out(x.begin(), x.end());
  for (double& v : out) v *= k;
  return out;
}

// Values of `t` along axis 0 with axis 1 at index j and every further axis at index 0.
std::vector<double> slice(const GriddedTable& t, std::size_t j, std::size_t k = 0) {
  const auto shape = t.grid().shape();
  std::size_t inner = 1;
  for (std::size_t a = 2; a < shape.size(); ++a) inner *= shape[a];
  std::vector<double> out;
  for (std::size_t i = 0; i < shape[0]; ++i)
    out.push_back(t.values()[(i * shape[1] + j) * inner + k]);
  return out;
}

// One line per breakpoint of axis 1 (`family_scale` and `family_unit` label them).
Figure family(const GriddedTable& t, std::string title, double y_scale, std::string y_label,
              double family_scale, const std::string& family_unit) {
  const auto& axes = t.grid().axes();
  Figure f{std::move(title), axes[0].name + " (deg)", std::move(y_label), {}};
  const std::vector<double> x = scaled(axes[0].breakpoints, 1.0 / kDegree);
  for (std::size_t j = 0; j < axes[1].breakpoints.size(); ++j)
    f.series.push_back({fmt::format("{} {:g} {}", axes[1].name,
                                    axes[1].breakpoints[j] * family_scale, family_unit),
                        x,
                        scaled(slice(t, j), y_scale),
                        {},
                        SeriesStyle::line});
  return f;
}

// The configuration of `totals` at (flap, CT), within round-off (nominal CTs are rounded
// multiples of a resolution, the truth's are decimal literals), or nullptr.
const database_builder::TotalsConfiguration* configuration_at(
    const database_builder::EstimatedTotals& totals, double flap, double ct) {
  for (const auto& c : totals.configurations)
    if (std::abs(c.flap - flap) < 1e-9 && std::abs(c.thrust_coefficient - ct) < 1e-9) return &c;
  return nullptr;
}

// The totals columns of campaign estimation and where the truth keeps each.
const std::map<std::string, std::function<double(const TotalsAtAlpha&)>>& columns() {
  using P = TotalsAtAlpha;
  static const std::map<std::string, std::function<double(const P&)>> m = {
      {"CX", [](const P& p) { return p.cx.value; }},
      {"CZ", [](const P& p) { return p.cz.value; }},
      {"Cm", [](const P& p) { return p.cm.value; }},
      {"CZq", [](const P& p) { return p.cz_q.value; }},
      {"Cmq", [](const P& p) { return p.cm_q.value; }},
      {"CZde", [](const P& p) { return p.cz_elevator.value; }},
      {"Cmde", [](const P& p) { return p.cm_elevator.value; }},
      {"CYbeta", [](const P& p) { return p.lateral.cy_beta.value; }},
      {"CYp", [](const P& p) { return p.lateral.cy_p.value; }},
      {"CYr", [](const P& p) { return p.lateral.cy_r.value; }},
      {"CYda", [](const P& p) { return p.lateral.cy_aileron.value; }},
      {"CYdr", [](const P& p) { return p.lateral.cy_rudder.value; }},
      {"Clbeta", [](const P& p) { return p.lateral.cl_beta.value; }},
      {"Clp", [](const P& p) { return p.lateral.cl_p.value; }},
      {"Clr", [](const P& p) { return p.lateral.cl_r.value; }},
      {"Clda", [](const P& p) { return p.lateral.cl_aileron.value; }},
      {"Cldr", [](const P& p) { return p.lateral.cl_rudder.value; }},
      {"Cnbeta", [](const P& p) { return p.lateral.cn_beta.value; }},
      {"Cnp", [](const P& p) { return p.lateral.cn_p.value; }},
      {"Cnr", [](const P& p) { return p.lateral.cn_r.value; }},
      {"Cnda", [](const P& p) { return p.lateral.cn_aileron.value; }},
      {"Cndr", [](const P& p) { return p.lateral.cn_rudder.value; }},
  };
  return m;
}

// The truth's value of a totals column at the estimate's reference elevator (the truth
// totals are at the truth's own trim elevator: CZ and Cm are moved along their elevator
// derivative) and with the thrust when the estimates include it.
double truth_value(const std::string& column, const TotalsAtAlpha& truth, double elevator,
                   double thrust_coefficient, bool add_thrust) {
  const double v = columns().at(column)(truth);
  const double de = elevator - truth.elevator;
  if (column == "CZ") return v + truth.cz_elevator.value * de;
  if (column == "Cm") return v + truth.cm_elevator.value * de;
  if (column == "CX" && add_thrust) return v + thrust_coefficient;
  return v;
}

std::string u3(double u) { return std::isfinite(u) ? f3(u) : "-"; }

// The verdict and a one-screen summary: the Theil U of every held-out maneuver on the
// channels it is judged on (a heat map against the limits), the truth recovery against its
// bounds, and the real-data result; then the contents.
void summary(Document& d, const PipelineCampaign& c, const PipelineResult& r,
             const std::string& publication) {
  std::vector<std::string> lines{publication};
  constexpr std::size_t kShown = 8;
  for (std::size_t i = 0; i < r.failures.size() && i < kShown; ++i)
    lines.push_back("Failed: " + r.failures[i]);
  if (r.failures.size() > kShown)
    lines.push_back(
        fmt::format("... and {} more failed limits (Replay validation, Truth "
                    "recovery).",
                    r.failures.size() - kShown));
  lines.push_back(c.synthetic ? "Data: SYNTHETIC (flown by tailsim's simulator against a known "
                                "truth database; docs/campaign.md), not flight-test data."
                              : "Data: real flight-test maneuvers where marked real below.");
  d.banner(r.passed(),
           r.passed() ? "PASSED every acceptance limit"
                      : fmt::format("FAILED {} acceptance limit{}", r.failures.size(),
                                    r.failures.size() == 1 ? "" : "s"),
           lines);

  // Heat map: maneuvers x judged channels.
  std::vector<std::string> channels;
  for (const auto& v : r.validation)
    for (const auto& ch : v.channels)
      if (ch.theil_u_max &&
          std::find(channels.begin(), channels.end(), ch.channel) == channels.end())
        channels.push_back(ch.channel);
  std::vector<std::vector<report::Cell>> rows;
  for (const auto& v : r.validation) {
    std::vector<report::Cell> row{{v.plan.id}, {v.synthetic ? "synthetic" : "real"}};
    for (const auto& name : channels) {
      const auto ch = std::find_if(v.channels.begin(), v.channels.end(),
                                   [&](const ChannelValidation& x) { return x.channel == name; });
      if (ch == v.channels.end() || !ch->theil_u_max)
        row.push_back({"", "muted"});
      else
        row.push_back({f3(ch->fit.theil_u), shade(ch->fit.theil_u, ch->theil_u_max)});
    }
    std::string means;
    bool means_ok = true;
    for (const auto& m : v.means) {
      means.append(means.empty() ? "" : "; ")
          .append(fmt::format("{} {} (ref. {})", m.axis, u3(m.candidate), u3(m.reference)));
      if (m.limit.max && !(m.candidate <= *m.limit.max)) means_ok = false;
      if (m.limit.below_reference && !(m.candidate < m.reference)) means_ok = false;
    }
    row.push_back({means, v.means.empty() ? "muted" : (means_ok ? "good" : "bad")});
    rows.push_back(std::move(row));
  }
  if (!rows.empty()) {
    d.heading("At a glance");
    std::vector<std::string> limits;
    for (const auto& name : channels) {
      std::optional<double> lo, hi;
      for (const auto& v : r.validation)
        for (const auto& ch : v.channels)
          if (ch.channel == name && ch.theil_u_max) {
            lo = lo ? std::min(*lo, *ch.theil_u_max) : *ch.theil_u_max;
            hi = hi ? std::max(*hi, *ch.theil_u_max) : *ch.theil_u_max;
          }
      limits.push_back(*lo == *hi ? fmt::format("{} {:.2f}", name, *lo)
                                  : fmt::format("{} {:.2f}..{:.2f}", name, *lo, *hi));
    }
    d.paragraph(fmt::format(
        "Theil U of each held-out maneuver's nonlinear replay with the candidate, on the "
        "channels it is judged on (blank: not judged on that channel). Blue: within 80 % of "
        "the limit; amber: within the limit but near it; orange, bold: over it. Limits: {}. "
        "Last column: mean U over the primary channels, with the built-in reference "
        "database's on the same replay.",
        fmt::join(limits, ", ")));
    std::vector<std::string> head{"maneuver", "data"};
    head.insert(head.end(), channels.begin(), channels.end());
    head.push_back("mean U candidate (reference)");
    d.cell_table(head, rows);
  }
  if (!r.recovery.empty()) {
    std::vector<std::vector<report::Cell>> rec;
    for (const auto& t : r.recovery) {
      if (!t.bound) continue;
      const double ratio = t.difference.max_abs / *t.bound;
      rec.push_back(
          {{t.difference.path},
           {fmt::format("{} {}", g4(t.difference.max_abs), t.difference.unit)},
           {fmt::format("{} {}", g4(*t.bound), t.difference.unit)},
           {fmt::format(
                "{:.0f} % {}", 100.0 * ratio,
                std::string(static_cast<std::size_t>(std::clamp(ratio, 0.0, 1.5) * 20.0), '#')),
            ratio > 1.0 ? "bad" : (ratio > 0.8 ? "near" : "good")}});
    }
    if (!rec.empty()) {
      d.paragraph(
          "Truth recovery: the largest error of each estimated table against the truth, "
          "as a share of its bound (details under Truth recovery).");
      d.cell_table({"table", "max |error|", "bound", "share of bound"}, rec);
    }
  }
  if (!r.nasa.empty())
    d.paragraph(fmt::format(
        "Real NASA Twin Otter data: {} maneuvers fitted by output error (section Real NASA "
        "Twin Otter maneuvers).",
        r.nasa.size()));
  d.contents();
  d.heading("Campaign");
  d.paragraph(fmt::format("Campaign {} ({}): {}.{}", c.name, c.path.string(), c.description,
                          c.synthetic
                              ? " SYNTHETIC: every maneuver was flown by tailsim's simulator "
                                "against a known truth database (docs/campaign.md); none "
                                "is flight-test data."
                              : ""));
  std::vector<std::vector<std::string>> failed;
  for (const auto& f : r.failures) failed.push_back({f});
  d.table({"failed limit"}, failed);
}

void data_check(Document& d, const PipelineResult& r) {
  d.heading("Data check: flight-path reconstruction");
  d.paragraph(
      "Constant biases of the accelerometers and rate gyros and the residual RMS of the "
      "reconstructed alpha, estimated per maneuver (estimation/data_compatibility.h). "
      "The corrected records are used from here on.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : r.checks) {
    const auto est = [&](const char* name, double scale) {
      for (const auto& e : c.check.estimates)
        if (e.name == name) return g4(e.value * scale);
      return std::string("—");
    };
    std::string alpha_rms = "—";
    for (const auto& f : c.check.residuals)
      if (f.channel == "alpha") alpha_rms = g4(f.rms / kDegree);
    const double g = 1.0 / units::kStandardGravity, deg = 1.0 / kDegree;
    rows.push_back({c.plan.id, c.plan.validation ? "validation" : "estimation",
                    estimation::to_string(c.check.status), est("ax_bias", g), est("ay_bias", g),
                    est("az_bias", g), est("p_bias", deg), est("q_bias", deg), est("r_bias", deg),
                    alpha_rms});
  }
  d.table({"maneuver", "split", "status", "ax bias (g)", "ay bias (g)", "az bias (g)",
           "p bias (deg/s)", "q bias (deg/s)", "r bias (deg/s)", "alpha RMS (deg)"},
          rows);
}

void estimates(Document& d, const PipelineCampaign& c, const PipelineResult& r) {
  const bool builtin_truth = synthetic::builtin_reference_spec(c.truth).has_value();
  d.heading("Estimates per alpha bin and curve fits");
  d.paragraph(fmt::format(
      "Per configuration (flap, CT) and 2-deg alpha bin, stepwise regression of each "
      "coefficient on the local variables (app/campaign_estimation.h); points are the bins' "
      "estimates with one-sigma bars (coloured-residual corrected), lines the fitted curves "
      "over the fitted range{}. {}",
      builtin_truth ? " and the truth (the reference totals, at the estimates' "
                      "reference elevator)"
                    : "",
      r.estimation.skipped.empty()
          ? std::string()
          : fmt::format("{} maneuvers of another ice state were not used for the totals.",
                        r.estimation.skipped.size())));
  for (const ConfigurationEstimation& ce : r.estimation.configurations)
    if (ce.local_model)
      d.paragraph(fmt::format(
          "Flap {:g} deg, CT {:g}: the data cover alpha {:.2f} .. {:.2f} deg, fewer than four "
          "populated bins, so one local model over that range instead of bins and curve fits "
          "(docs/estimation.md): its reference elevator is its own trim line, and it is "
          "tabulated on the breakpoints that enclose the range (the points at the range's "
          "edges are extrapolated).",
          ce.flap / kDegree, ce.thrust_coefficient, ce.covered_alpha_min / kDegree,
          ce.covered_alpha_max / kDegree));
  const database_builder::EstimatedTotals truth = builtin_truth
                                                      ? synthetic::builtin_reference_totals(c.truth)
                                                      : database_builder::EstimatedTotals{};
  const bool add_thrust = r.estimation.totals.cx_includes_thrust && !truth.cx_includes_thrust;
  if (r.estimation.configurations.empty()) return;
  const auto flaps = database_builder::flap_settings(r.estimation.totals);
  // One colour (and marker) per thrust coefficient, the same in every figure.
  std::vector<double> cts;
  for (const auto& ce : r.estimation.configurations)
    if (std::none_of(cts.begin(), cts.end(),
                     [&](double x) { return std::abs(x - ce.thrust_coefficient) < 1e-9; }))
      cts.push_back(ce.thrust_coefficient);
  std::sort(cts.begin(), cts.end());
  const auto colour_of = [&](double ct) {
    return static_cast<int>(
        std::find_if(cts.begin(), cts.end(), [&](double x) { return std::abs(x - ct) < 1e-9; }) -
        cts.begin());
  };
  for (const ColumnFit& column : r.estimation.configurations.front().columns) {
    for (const double flap : flaps) {
      Figure f{fmt::format("{} per alpha bin, flap {:g} deg", column.column, flap / kDegree),
               "alpha (deg)",
               column.column + (column.term == "bias" ? " (1)" : " (per rad)"),
               {}};
      std::vector<std::string> without_truth;
      // The range the curves span (fits and truth): a bin far outside it is an outlier,
      // drawn clipped at the edge and listed in the caption instead of stretching the axis.
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t k = 0; k < r.estimation.configurations.size(); ++k) {
        const ConfigurationEstimation& ce = r.estimation.configurations[k];
        if (std::abs(ce.flap - flap) > 1e-9) continue;
        const auto col =
            std::find_if(ce.columns.begin(), ce.columns.end(),
                         [&](const ColumnFit& x) { return x.column == column.column; });
        const auto eq =
            std::find_if(ce.equations.begin(), ce.equations.end(),
                         [&](const EquationBins& e) { return e.channel == col->channel; });
        const std::string ct = fmt::format("CT {:g}", ce.thrust_coefficient);
        const int colour = colour_of(ce.thrust_coefficient);
        Series bins{ct + " bins", {}, {}, {}, SeriesStyle::error_bars, colour};
        for (const auto& b : estimation::term_series(eq->bins, col->term)) {
          bins.x.push_back(b.alpha / kDegree);
          bins.y.push_back(b.value);
          bins.y_error.push_back(b.sigma);
        }
        Series fit{ct + " fit", {}, {}, {}, SeriesStyle::line, colour};
        for (std::size_t i = 0; i < col->fit.breakpoints.size(); ++i) {
          if (col->fit.extrapolated[i]) continue;
          fit.x.push_back(col->fit.breakpoints[i] / kDegree);
          fit.y.push_back(col->fit.values[i]);
          lo = std::min(lo, col->fit.values[i]);
          hi = std::max(hi, col->fit.values[i]);
        }
        f.series.push_back(std::move(bins));
        f.series.push_back(std::move(fit));
        const auto* tc = configuration_at(truth, ce.flap, ce.thrust_coefficient);
        const auto* est = configuration_at(r.estimation.totals, ce.flap, ce.thrust_coefficient);
        if (builtin_truth && columns().contains(column.column) && !(tc && est))
          without_truth.push_back(ct);
        if (tc && est && columns().contains(column.column)) {
          Series t{ct + " truth", {}, {}, {}, SeriesStyle::truth, colour};
          for (const TotalsAtAlpha& p : tc->points) {
            if (p.alpha < est->alpha_min - 1e-12 || p.alpha > est->alpha_max + 1e-12) continue;
            // The estimate's reference elevator at this alpha (its breakpoints are the truth's
            // when both use the standard ones; else the nearest).
            const auto near =
                std::min_element(est->points.begin(), est->points.end(),
                                 [&](const TotalsAtAlpha& a, const TotalsAtAlpha& b) {
                                   return std::abs(a.alpha - p.alpha) < std::abs(b.alpha - p.alpha);
                                 });
            t.x.push_back(p.alpha / kDegree);
            t.y.push_back(
                truth_value(column.column, p, near->elevator, ce.thrust_coefficient, add_thrust));
            lo = std::min(lo, t.y.back());
            hi = std::max(hi, t.y.back());
          }
          f.series.push_back(std::move(t));
        }
      }
      std::string outliers;
      if (std::isfinite(lo) && std::isfinite(hi)) {
        // Half the curves' span (at least a tenth of their magnitude) on either side.
        const double margin = std::max(0.5 * (hi - lo), 0.1 * std::max(std::abs(lo), std::abs(hi)));
        if (margin > 0.0) {
          f.y_min = lo - margin;
          f.y_max = hi + margin;
          int count = 0;
          std::string listed;
          for (const Series& se : f.series) {
            if (se.style != SeriesStyle::error_bars) continue;
            for (std::size_t i = 0; i < se.y.size(); ++i)
              if (se.y[i] < f.y_min || se.y[i] > f.y_max) {
                ++count;
                listed.append(listed.empty() ? "" : ", ")
                    .append(fmt::format("{} at {:g} deg: {} +- {}",
                                        se.label.substr(0, se.label.size() - 5), se.x[i],
                                        g4(se.y[i]), g4(se.y_error[i])));
              }
          }
          if (count > 0)
            outliers = fmt::format(
                " {} bin estimate{} outside the plotted range (clipped at the edge; usually a "
                "top or bottom alpha bin with few samples or little excitation, which the curve "
                "fit weights by its large sigma): {}.",
                count, count == 1 ? "" : "s", listed);
        }
      }
      const std::string truth_note =
          without_truth.empty()
              ? std::string()
              : fmt::format(
                    " No truth curve for {}: the truth totals have no configuration at "
                    "flap {:g} deg with that CT (the truth is tabulated only at the "
                    "reference model's own configurations).",
                    fmt::join(without_truth, ", "), flap / kDegree);
      d.figure(std::move(f), slug(fmt::format("est_{}_f{:g}", column.column, flap / kDegree)),
               fmt::format("{} ({} equation, term {}) at flap {:g} deg: bins with one-sigma bars, "
                           "fitted curve solid, truth dotted.{}{}",
                           column.column, column.channel, column.term, flap / kDegree, truth_note,
                           outliers));
    }
  }
}

void candidate_tables(Document& d, const PipelineResult& r) {
  const AeroDatabase& db = r.built->database;
  d.heading("Candidate database");
  d.paragraph(fmt::format("{}: {} ({}).", r.candidate.string(), db.identity().name,
                          db.identity().source_notes));
  // What the pipeline decided about the data on the way (adopted geometry, moment
  // reference, mass, the elevator matched per side).
  for (const std::string& note : r.notes) d.paragraph("The pipeline decided: " + note + ".");
  if (r.inputs) {
    d.figure(family(r.inputs->section_clean.cl, "Tail section lift, clean (wind-tunnel data)", 1.0,
                    "Cl (1)", 1.0 / kDegree, "deg"),
             "section_cl_clean", "2-D tail section lift coefficient, clean, per elevator.");
    d.figure(family(r.inputs->section_iced.cl, "Tail section lift, iced (wind-tunnel data)", 1.0,
                    "Cl (1)", 1.0 / kDegree, "deg"),
             "section_cl_iced", "2-D tail section lift coefficient, iced, per elevator.");
  }
  for (const IceState ice : {IceState::clean, IceState::iced}) {
    const char* name = ice == IceState::clean ? "clean" : "iced";
    d.figure(family(db.tail(ice).lift, fmt::format("3-D tail lift CL_t, {}", name), 1.0, "CL_t (1)",
                    1.0 / kDegree, "deg"),
             fmt::format("tail_cl_{}", name),
             fmt::format("3-D tailplane lift on S_t, {} tail, per elevator.", name));
    d.figure(family(db.tail(ice).hinge_moment, fmt::format("Elevator hinge moment Ch_t, {}", name),
                    1.0, "Ch_t (1)", 1.0 / kDegree, "deg"),
             fmt::format("tail_ch_{}", name),
             fmt::format("Elevator hinge-moment coefficient, {} tail, per elevator.", name));
  }
  d.figure(family(db.downwash().epsilon, "Downwash at CT 0", 1.0 / kDegree, "epsilon (deg)",
                  1.0 / kDegree, "deg"),
           "downwash", "Downwash angle at the tail per flap setting (CT 0, first airspeed).");
  for (const auto& [table, label] : {std::pair{&db.wing_body().cz, "CZ_wb (1)"},
                                     {&db.wing_body().cm, "Cm_wb (1)"},
                                     {&db.wing_body().cx, "CX_wb (1)"}}) {
    Figure f = family(*table, fmt::format("Wing-body {} at CT 0", table->name()), 1.0, label,
                      1.0 / kDegree, "deg");
    d.figure(std::move(f), slug("wb_" + table->name()),
             fmt::format("Wing-body {} (tail separated) per flap, CT 0, over the whole extended "
                         "alpha range.",
                         table->name()));
  }
}

void validation(Document& d, const PipelineCampaign& campaign, const PipelineResult& r) {
  d.heading("Replay validation");
  d.paragraph(fmt::format(
      "Every held-out maneuver replayed through the nonlinear 6-DOF simulator with its measured "
      "surfaces, thrust and mass properties, with the candidate and, the same way, with the "
      "built-in reference database ({}). Theil U = rms(e)/(rms(s)+rms(m)); the measured peak is "
      "the largest excursion from the start, the simulated one the same-sign excursion within "
      "1 s of it (simulator/fit_metrics.h). Data: real (flight test) or synthetic (flown by "
      "tailsim's simulator).",
      campaign.replay_start.window
          ? fmt::format("from the initial state and trim biases estimated over at most the first "
                        "{:g} s before the first input: docs/pipeline.md \"How a replay starts\"",
                        campaign.replay_start.window->max_duration)
          : std::string("from the measured first sample")));
  const bool tuned = r.tune.has_value();
  std::vector<std::vector<std::string>> means;
  for (const auto& v : r.validation)
    for (const auto& m : v.means) {
      std::vector<std::string> row{
          v.plan.id,       v.synthetic ? "synthetic" : "real",
          m.axis,          fmt::format("{}", fmt::join(m.limit.channels, " ")),
          u3(m.candidate), u3(m.reference)};
      if (tuned) row.push_back(u3(m.tuned));
      row.push_back(m.limit.max ? fmt::format("{:.2f}", *m.limit.max) : "");
      row.push_back(m.limit.below_reference ? "below reference" : "");
      means.push_back(std::move(row));
    }
  std::vector<std::string> head{
      "maneuver", "data", "axis", "primary channels", "mean U candidate", "mean U reference"};
  if (tuned) head.push_back("mean U tuned");
  head.insert(head.end(), {"limit", ""});
  d.table(head, means);

  // Per channel: the judged ones (a limit, or a primary channel of a mean) in the table,
  // every other compared channel behind a click (they are not judged: beta on a
  // longitudinal maneuver barely moves, so its Theil U is near 1 and means nothing).
  const auto judged_on = [](const ValidationReplay& v, const ChannelValidation& ch) {
    if (ch.theil_u_max) return true;
    for (const auto& m : v.means)
      if (std::find(m.limit.channels.begin(), m.limit.channels.end(), ch.channel) !=
          m.limit.channels.end())
        return true;
    return false;
  };
  std::vector<std::vector<report::Cell>> judged_rows, other_rows;
  for (const auto& v : r.validation)
    for (const auto& ch : v.channels) {
      const auto [k, unit] = display(ch.channel);
      const bool judged = judged_on(v, ch);
      std::vector<report::Cell> row{
          {v.plan.id},
          {ch.channel},
          {f3(ch.fit.theil_u), judged ? shade(ch.fit.theil_u, ch.theil_u_max) : "muted"},
          {u3(ch.theil_u_reference)}};
      if (tuned) row.push_back({u3(ch.theil_u_tuned)});
      row.insert(row.end(), {{ch.theil_u_max ? fmt::format("{:.2f}", *ch.theil_u_max) : ""},
                             {fmt::format("{} {}", g4(ch.fit.rms * k), unit)},
                             {f3(ch.fit.correlation)},
                             {fmt::format("{} {}", g4(ch.fit.trim_error * k), unit)},
                             {fmt::format("{} {}", g4(ch.fit.peak_value_error * k), unit)},
                             {fmt::format("{:.2f}", ch.fit.peak_time_shift)},
                             {!ch.theil_u_max                     ? ""
                              : ch.fit.theil_u <= *ch.theil_u_max ? "ok"
                                                                  : "FAIL"}});
      (judged ? judged_rows : other_rows).push_back(std::move(row));
    }
  head = {"maneuver", "channel", "Theil U", "U reference"};
  if (tuned) head.push_back("U tuned");
  head.insert(head.end(),
              {"limit", "RMS", "corr", "trim error", "peak value error", "peak shift (s)", ""});
  d.paragraph(
      "The judged channels of each maneuver (its limits and the primary channels of "
      "its mean):");
  d.cell_table(head, judged_rows);
  if (!other_rows.empty()) {
    d.begin_details(
        fmt::format("The other {} compared channels (not judged; shown for "
                    "information)",
                    other_rows.size()));
    d.cell_table(head, other_rows);
    d.end_details();
  }

  std::vector<std::vector<std::string>> windows;
  for (const auto& v : r.validation)
    for (const auto& [name, o] :
         {std::pair{"candidate", &v.candidate}, {"reference", &v.reference}})
      if (o->start)
        windows.push_back(
            {v.plan.id, name, fmt::format("{:.2f}", o->start->duration),
             fmt::format("{:+.4f}", o->start->bias.cx), fmt::format("{:+.4f}", o->start->bias.cy),
             fmt::format("{:+.4f}", o->start->bias.cz), fmt::format("{:+.5f}", o->start->bias.cl),
             fmt::format("{:+.5f}", o->start->bias.cm), fmt::format("{:+.5f}", o->start->bias.cn)});
  if (!windows.empty()) {
    d.paragraph(
        "Start windows: the trim biases (constant coefficient increments) that hold the "
        "model, at the measured states of the quiet start, at the measured forces and "
        "moments. A large bias says how far the database is from the record's trim.");
    d.table({"maneuver", "database", "window (s)", "dCX", "dCY", "dCZ", "dCl", "dCm", "dCn"},
            windows);
  }

  for (const auto& v : r.validation) {
    if (!v.failures.empty())
      d.paragraph(fmt::format("{}: {}", v.plan.id, fmt::join(v.failures, "; ")));
    if (v.candidate.simulated.time.empty()) continue;
    std::vector<std::string> judged;
    for (const auto& m : v.means)
      judged.insert(judged.end(), m.limit.channels.begin(), m.limit.channels.end());
    {
      // The inputs the replay was driven by, first in the maneuver's row of figures.
      const auto& time = v.candidate.simulated.time;
      Figure f{fmt::format("{}: inputs", v.plan.id), "time (s)", "surface deflection (deg)", {}};
      for (const char* input : {"elevator", "aileron", "rudder"})
        if (v.measured.has(input) && v.measured.values(input).size() == time.size())
          f.series.push_back({input,
                              time,
                              scaled(v.measured.values(input), 1.0 / kDegree),
                              {},
                              SeriesStyle::line});
      d.figure(std::move(f), slug(fmt::format("val_{}_inputs", v.plan.id)),
               fmt::format("{}: the measured surfaces, the replay's inputs (deg).", v.plan.id));
    }
    for (const auto& ch : v.channels) {
      // the channels the maneuver is judged on
      if (!ch.theil_u_max && std::find(judged.begin(), judged.end(), ch.channel) == judged.end())
        continue;
      const auto [k, unit] = display(ch.channel);
      Figure f{fmt::format("{}: {}", v.plan.id, ch.channel),
               "time (s)",
               fmt::format("{} ({})", ch.channel, unit),
               {}};
      const auto& time = v.candidate.simulated.time;
      // Fixed colours in every time history: measured black, candidate orange, reference
      // blue, tuned green.
      f.series.push_back(
          {"measured", time, scaled(v.measured.values(ch.channel), k), {}, SeriesStyle::line, 0});
      f.series.push_back({"simulated (candidate)",
                          time,
                          scaled(*simulated_channel(ch.channel, v.candidate.simulated), k),
                          {},
                          SeriesStyle::line,
                          1});
      if (v.reference.ok())
        f.series.push_back({"simulated (reference)",
                            time,
                            scaled(*simulated_channel(ch.channel, v.reference.simulated), k),
                            {},
                            SeriesStyle::line,
                            2});
      if (v.tuned && v.tuned->ok())
        f.series.push_back({"simulated (tuned)",
                            time,
                            scaled(*simulated_channel(ch.channel, v.tuned->simulated), k),
                            {},
                            SeriesStyle::line,
                            3});
      d.figure(std::move(f), slug(fmt::format("val_{}_{}", v.plan.id, ch.channel)),
               fmt::format("{} {}: Theil U {:.3f} (reference {}{}).", v.plan.id, ch.channel,
                           ch.fit.theil_u, u3(ch.theil_u_reference),
                           tuned ? fmt::format(", tuned {}", u3(ch.theil_u_tuned)) : ""));
    }
  }
}

void tuning(Document& d, const PipelineResult& r) {
  if (!r.tune) return;
  d.heading("Tuning on the estimation maneuvers");
  d.paragraph(fmt::format(
      "The candidate tuned by output error through the nonlinear simulator (docs/output-error.md), "
      "each axis's tables on that axis's estimation maneuvers, in the order below; written to {}. "
      "The held-out maneuvers replayed with it are in the validation tables above (U tuned). The "
      "candidate, not the tuned database, is what the acceptance judges and what is published.",
      r.tune->database.string()));
  std::vector<std::vector<std::string>> rows;
  for (const TuneStage& stage : r.tune->stages)
    for (std::size_t i = 0; i < stage.parameters.size(); ++i) {
      const estimation::OeParameter& p = stage.result.parameters[i];
      rows.push_back(
          {stage.axis, fmt::format("{}", fmt::join(stage.maneuvers, " ")), stage.parameters[i].name,
           g4(stage.start[static_cast<Eigen::Index>(i)]), g4(p.value), g4(p.crb),
           g4(p.stderr_corrected),
           fmt::format("{:.6g} -> {:.6g} ({})", stage.result.cost_initial, stage.result.cost_final,
                       estimation::to_string(stage.result.status))});
    }
  d.table({"axis", "maneuvers", "parameter", "initial", "tuned", "Cramer-Rao bound",
           "corrected sigma", "cost"},
          rows);
}

void recovery(Document& d, const PipelineResult& r) {
  if (r.recovery.empty()) return;
  d.heading("Truth recovery");
  d.paragraph(
      "The candidate's tables estimated from flight data against the truth database, "
      "over the grid points inside the flight-tested range of each configuration "
      "(database_builder/truth_recovery.h).");
  std::vector<std::vector<std::string>> rows;
  for (const auto& t : r.recovery) {
    std::string where;
    for (const auto& w : t.difference.where)
      where.append(where.empty() ? "" : ", ")
          .append(w.unit == "rad" ? fmt::format("{} {:g} deg", w.axis, w.value / kDegree)
                                  : fmt::format("{} {:g}", w.axis, w.value));
    rows.push_back({t.difference.path, t.difference.unit, std::to_string(t.difference.points),
                    g4(t.difference.max_abs), where, g4(t.difference.rms),
                    t.bound ? g4(*t.bound) : "",
                    !t.bound     ? ""
                    : t.passed() ? "ok"
                                 : "FAIL"});
  }
  d.table({"table", "unit", "points", "max |error|", "at", "RMS error", "bound", ""}, rows);
}

void nasa(Document& d, const PipelineResult& r) {
  d.heading("Real NASA Twin Otter maneuvers: output-error fits");
  if (!r.nasa_note.empty()) d.paragraph(r.nasa_note);
  if (r.nasa.empty()) return;
  d.paragraph(
      "Real flight data (NASA Glenn Twin Otter, 2002, as distributed with SIDPAC; read "
      "from ../shared, never copied). Each maneuver's derivatives estimated by output "
      "error with its model; the fitted model's outputs against the measured ones. This is "
      "a fit to the data it was estimated from, not a replay of the candidate: the "
      "real-data campaign (data/campaigns/nasa_twin_otter.toml) replays real maneuvers "
      "through the database.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& n : r.nasa)
    for (std::size_t j = 0; j < n.outputs.size(); ++j)
      rows.push_back({n.file, n.model, n.outputs[j], f3(n.fits[j].theil_u),
                      fmt::format("{} {}", g4(n.fits[j].rms * nasa_display(n.outputs[j]).first),
                                  nasa_display(n.outputs[j]).second),
                      f3(n.fits[j].correlation)});
  d.table({"file", "model", "output", "Theil U", "RMS", "corr"}, rows);
  for (const auto& n : r.nasa)
    for (std::size_t j = 0; j < n.outputs.size(); ++j) {
      const auto [k, unit] = nasa_display(n.outputs[j]);
      Figure f{fmt::format("{}: {}", n.file, n.outputs[j]),
               "time (s)",
               fmt::format("{} ({})", n.outputs[j], unit),
               {}};
      f.series.push_back({"measured", n.time, scaled(n.measured[j], k), {}, SeriesStyle::line, 0});
      f.series.push_back(
          {"output-error model", n.time, scaled(n.fitted[j], k), {}, SeriesStyle::line, 1});
      d.figure(std::move(f), slug(fmt::format("nasa_{}_{}", n.file, n.outputs[j])),
               fmt::format("{} {} ({}): Theil U {:.3f}.", n.file, n.outputs[j], n.model,
                           n.fits[j].theil_u));
    }
}

void stepwise_logs(Document& d, const PipelineResult& r) {
  d.heading("Stepwise-regression logs");
  std::vector<std::vector<std::string>> rows;
  for (const auto& ce : r.estimation.configurations)
    for (const auto& eq : ce.equations)
      for (const auto& b : eq.bins) {
        std::string steps, terms;
        for (const auto& s : b.steps)
          steps.append(steps.empty() ? "" : "; ")
              .append(fmt::format("{} {} (F {:.3g}, PSE {:.3g})", estimation::to_string(s.action),
                                  s.term, s.partial_f, s.pse));
        for (const auto& t : b.fit.terms) terms.append(terms.empty() ? "" : " ").append(t.name);
        rows.push_back(
            {fmt::format("flap {:g} deg, CT {:g}", ce.flap / kDegree, ce.thrust_coefficient),
             eq.channel, fmt::format("{:g}..{:g}", b.lower / kDegree, b.upper / kDegree),
             std::to_string(b.samples), b.ok() ? "ok" : b.message, terms,
             b.ok() ? fmt::format("{:.4f}", b.fit.r2) : "", steps});
      }
  d.table({"configuration", "equation", "alpha bin (deg)", "samples", "status", "model terms", "R2",
           "steps"},
          rows);
}

}  // namespace

fs::path write_pipeline_report(const PipelineCampaign& campaign, const PipelineResult& result,
                               const std::string& publication, const fs::path& folder,
                               unsigned threads) {
  Document d(folder / "figures");
  summary(d, campaign, result, publication);
  data_check(d, result);
  estimates(d, campaign, result);
  if (result.built) candidate_tables(d, result);
  validation(d, campaign, result);
  tuning(d, result);
  recovery(d, result);
  // Only a campaign that lists real NASA maneuvers (the Twin Otter's) gets their section.
  if (!campaign.nasa.empty()) nasa(d, result);
  stepwise_logs(d, result);
  const fs::path html = folder / "report.html";
  d.write(fmt::format("tailsim pipeline: {}", campaign.name), html, threads);
  return html;
}

}  // namespace tailsim::workflows

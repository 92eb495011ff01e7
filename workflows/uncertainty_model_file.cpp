#include "workflows/uncertainty_model_file.h"

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "database_builder/registry_path.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

constexpr const char* kDocs = "docs/risk.md";

std::optional<UncertainInput> parse_input(std::string_view name) {
  for (std::size_t i = 0; i < kUncertainInputs; ++i)
    if (to_string(static_cast<UncertainInput>(i)) == name) return static_cast<UncertainInput>(i);
  return std::nullopt;
}

std::string known_inputs() {
  std::string s;
  for (std::size_t i = 0; i < kUncertainInputs; ++i)
    s += (i ? ", " : "") + std::string(to_string(static_cast<UncertainInput>(i)));
  return s;
}

std::optional<InputDistribution> parse_distribution(std::string_view s) {
  if (s == "normal") return InputDistribution::normal;
  if (s == "uniform") return InputDistribution::uniform;
  return std::nullopt;
}

std::string_view to_string(InputDistribution d) {
  return d == InputDistribution::normal ? "normal" : "uniform";
}

UncertaintyModel no_uncertainty() {
  UncertaintyModel m;
  for (std::size_t i = 0; i < kUncertainInputs; ++i) m.correlation[i * kUncertainInputs + i] = 1.0;
  return m;
}

}  // namespace

UncertaintyModel read_uncertainty_toml(const std::filesystem::path& file) {
  const TomlReader r(file, kDocs);
  const toml::table root = r.parse();
  r.known(root, {"inputs", "correlation"}, "the model file");
  UncertaintyModel m = no_uncertainty();
  const toml::table& inputs = r.table(root, "inputs");
  for (const auto& [key, node] : inputs) {
    const std::string name(key.str());
    const std::optional<UncertainInput> input = parse_input(name);
    if (!input)
      r.fail(node.source(), name, "unknown uncertain input", "use one of " + known_inputs());
    const toml::table* t = node.as_table();
    if (t == nullptr)
      r.fail(node.source(), name, "an input is a table",
             "write e.g. " + name + " = { distribution = \"normal\", spread = 0.01 }");
    r.known(*t, {"distribution", "spread"}, "inputs." + name);
    const std::optional<InputDistribution> d =
        parse_distribution(*r.text(*t, "distribution", true));
    if (!d)
      r.fail(t->source(), name + ".distribution", "unknown distribution", "give normal or uniform");
    // Generous bounds: scales of +-100 %, angles of +-0.5 rad, slopes of 10 per rad.
    const double spread = r.need_in(*t, "spread", Range{0.0, 10.0, unit_of(*input)});
    m.inputs[static_cast<std::size_t>(*input)] = {*d, spread};
  }
  for (const toml::table* c : r.tables(root, "correlation", false)) {
    r.known(*c, {"inputs", "value"}, "correlation");
    const toml::array* pair = c->get("inputs") ? c->get("inputs")->as_array() : nullptr;
    if (pair == nullptr || pair->size() != 2 || !(*pair)[0].is_string() || !(*pair)[1].is_string())
      r.fail(c->source(), "correlation.inputs", "a correlation names two inputs",
             "write inputs = [\"cm_wb_offset\", \"cm_wb_alpha_slope\"]");
    const auto a = parse_input(*(*pair)[0].value<std::string>());
    const auto b = parse_input(*(*pair)[1].value<std::string>());
    if (!a || !b)
      r.fail(c->source(), "correlation.inputs", "unknown uncertain input",
             "use one of " + known_inputs());
    if (*a == *b)
      r.fail(c->source(), "correlation.inputs", "an input's correlation with itself is 1",
             "name two different inputs");
    const double v = r.need_in(*c, "value", Range{-1.0, 1.0, ""});
    const auto i = static_cast<std::size_t>(*a), j = static_cast<std::size_t>(*b);
    m.correlation[i * kUncertainInputs + j] = v;
    m.correlation[j * kUncertainInputs + i] = v;
  }
  try {
    (void)correlation_factor(m);
  } catch (const InputError& e) {
    throw InputError({.file = file.string(), .channel = "correlation"}, e.problem(), e.fix());
  }
  return m;
}

void write_uncertainty_group(const hdf5::Group& root, const UncertaintyModel& model,
                             const std::string& source) {
  const hdf5::Group g = root.create_group("uncertainty");
  g.write_string_attribute("schema", kUncertaintySchema);
  g.write_string_attribute("version", kUncertaintyVersion);
  g.write_string_attribute("source", source);
  std::vector<std::string> names, units, distributions;
  std::vector<double> spreads;
  for (std::size_t i = 0; i < kUncertainInputs; ++i) {
    names.emplace_back(to_string(static_cast<UncertainInput>(i)));
    units.emplace_back(unit_of(static_cast<UncertainInput>(i)));
    distributions.emplace_back(to_string(model.inputs[i].distribution));
    spreads.push_back(model.inputs[i].spread);
  }
  g.write_strings_attribute("inputs", names);
  g.write_strings_attribute("units", units);
  g.write_strings_attribute("distributions", distributions);
  g.write_doubles_attribute("spreads", spreads);
  g.write_doubles_attribute("correlation", model.correlation);
}

std::optional<UncertaintyModel> read_uncertainty_group(const hdf5::Group& root) {
  if (!root.exists("uncertainty")) return std::nullopt;
  const hdf5::Group g = root.open_group("uncertainty");
  if (g.read_string_attribute("schema") != kUncertaintySchema ||
      g.read_string_attribute("version").substr(0, 2) != "1.")
    throw g.error("not a tailsim-uncertainty 1.x group", "use a file written by this tailsim");
  const std::vector<std::string> names = g.read_strings_attribute("inputs");
  const std::vector<std::string> distributions = g.read_strings_attribute("distributions");
  const std::vector<double> spreads = g.read_doubles_attribute("spreads");
  const std::vector<double> correlation = g.read_doubles_attribute("correlation");
  const std::size_t n = names.size();
  if (distributions.size() != n || spreads.size() != n || correlation.size() != n * n)
    throw g.error("inputs, distributions, spreads and correlation differ in length",
                  "write the model again with 'tailsim db uncertainty'");
  UncertaintyModel m = no_uncertainty();
  std::vector<std::size_t> index(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto input = parse_input(names[k]);
    const auto d = parse_distribution(distributions[k]);
    if (!input || !d || !(spreads[k] >= 0.0))
      throw g.error("unknown input or distribution '" + names[k] + "', or a negative spread",
                    "write the model again with this tailsim (inputs: " + known_inputs() + ")");
    index[k] = static_cast<std::size_t>(*input);
    m.inputs[index[k]] = {*d, spreads[k]};
  }
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      m.correlation[index[a] * kUncertainInputs + index[b]] = correlation[a * n + b];
  try {
    (void)correlation_factor(m);
  } catch (const InputError& e) {
    throw g.error(e.problem(), e.fix());
  }
  return m;
}

std::optional<UncertaintyModel> read_uncertainty_model(const std::filesystem::path& database) {
  const hdf5::File file = hdf5::File::open(database);
  return read_uncertainty_group(file.root());
}

void write_uncertainty_into_candidate(const std::filesystem::path& candidate,
                                      const UncertaintyModel& model, const std::string& source) {
  database_builder::refuse_output_in_registry(candidate);
  std::ifstream in(candidate, std::ios::binary);
  if (!in)
    throw InputError({.file = candidate.string()}, "cannot read the candidate",
                     "give the path of a database .h5 written by tailsim build");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string updated =
      hdf5::updated_image(candidate.string(), bytes, [&](const hdf5::Group& root) {
        if (root.has_attribute("release_version"))
          throw root.error("a published database never changes",
                           "write the model into the candidate it was published from, then "
                           "publish that as a new version");
        if (root.exists("uncertainty"))
          throw root.error("the candidate already records an uncertainty model",
                           "write the model into a fresh copy of the candidate (tailsim build)");
        write_uncertainty_group(root, model, source);
      });
  write_file_atomically(candidate, Publish::replace, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(updated.data(), static_cast<std::streamsize>(updated.size()));
    out.close();
    if (!out)
      throw InputError({.file = candidate.string()}, "cannot write the candidate",
                       "check the free disk space of its folder");
  });
}

}  // namespace tailsim::workflows

#include "app/usage_hint.h"

#include <algorithm>

#include "core/nearest_name.h"

namespace tailsim::cli {
namespace {

const CLI::App* subcommand(const CLI::App& app, const std::string& name) {
  const auto found = app.get_subcommands([&](const CLI::App* s) { return s->check_name(name); });
  return found.empty() ? nullptr : found.front();
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(s->get_name());
  return names;
}

std::vector<std::string> long_options(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* a = &app; a != nullptr; a = a->get_parent())
    for (const CLI::Option* o : a->get_options())
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  return names;
}

std::string command_path(const CLI::App& app) {
  return app.get_parent() == nullptr ? std::string("tailsim")
                                     : command_path(*app.get_parent()) + " " + app.get_name();
}

bool takes_value(const CLI::App& app, const std::string& flag) {
  for (const CLI::App* a = &app; a != nullptr; a = a->get_parent())
    for (const CLI::Option* o : a->get_options())
      if (o->check_lname(flag.substr(2))) return o->get_items_expected_min() > 0;
  return false;
}

}  // namespace

std::string usage_hint(const CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* at = &app;
  bool positional_seen = false;  // after a command's first operand, words are operands
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") break;
    if (a.rfind("--", 0) == 0) {
      const std::string flag = a.substr(0, a.find('='));
      const std::vector<std::string> known = long_options(*at);
      if (std::find(known.begin(), known.end(), flag) == known.end())
        return "unknown option '" + flag + "' for '" + command_path(*at) + "'" +
               did_you_mean(flag, known);
      if (a.find('=') == std::string::npos && takes_value(*at, flag)) ++i;  // skip its value
      continue;
    }
    if (a.size() > 1 && a[0] == '-') continue;  // short options: CLI11's message is clear
    if (positional_seen) continue;
    if (const CLI::App* s = subcommand(*at, a)) {
      at = s;
      continue;
    }
    const std::vector<std::string> commands = subcommand_names(*at);
    if (!commands.empty() && at->get_require_subcommand_min() > 0)
      return "unknown command '" + a + "' for '" + command_path(*at) + "'" +
             did_you_mean(a, commands);
    positional_seen = true;
  }
  return {};
}

}  // namespace tailsim::cli

#include "app/command_line.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>

#include "dffd/number_limits.h"

namespace handrig::app {

std::optional<double> parse_number(std::string_view text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || magnitude_problem(value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::pair<int, int>> parse_size(std::string_view text, int min, int max) {
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  const std::optional<int> w = parse_int(text.substr(0, x)), h = parse_int(text.substr(x + 1));
  if (!w || !h || *w < min || *w > max || *h < min || *h > max) return std::nullopt;
  return std::pair{*w, *h};
}

bool ParsedArgs::has(const std::string& name) const {
  return std::any_of(options_.begin(), options_.end(), [&](const auto& o) { return o.first == name; });
}

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
  for (auto it = options_.rbegin(); it != options_.rend(); ++it)
    if (it->first == name) return it->second;
  return std::nullopt;
}

std::vector<std::string> ParsedArgs::values(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [n, v] : options_)
    if (n == name) out.push_back(v);
  return out;
}

void ParsedArgs::add(const std::string& name, const std::string& value) { options_.emplace_back(name, value); }

ParsedArgs parse_args(std::span<const std::string> args, std::span<const OptionSpec> spec, const std::string& usage) {
  ParsedArgs parsed;
  bool options_done = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (options_done || word == "-" || !word.starts_with("-")) {
      parsed.positionals.push_back(word);
      continue;
    }
    if (word == "--") {
      options_done = true;
      continue;
    }
    if (!word.starts_with("--")) throw UsageError("unknown option " + word, usage);
    const std::size_t eq = word.find('=');
    const std::string name = word.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    const auto option = std::find_if(spec.begin(), spec.end(), [&](const OptionSpec& o) { return o.name == name; });
    if (option == spec.end()) throw UsageError("unknown option --" + name, usage);
    if (!option->repeatable && parsed.has(name)) throw UsageError("--" + name + " is given twice", usage);
    if (!option->takes_value) {
      if (eq != std::string::npos) throw UsageError("--" + name + " takes no value", usage);
      parsed.add(name, "");
    } else {
      const std::string value = eq != std::string::npos ? word.substr(eq + 1) : i + 1 < args.size() ? args[++i] : "";
      if (value.empty()) throw UsageError("--" + name + " needs a value", usage);
      parsed.add(name, value);
    }
  }
  return parsed;
}

std::optional<ParsedArgs> parse_command(std::span<const std::string> args, const CommandSyntax& syntax) {
  std::vector<OptionSpec> options = syntax.options;
  if (!syntax.help.empty()) options.push_back({"help", false});
  ParsedArgs parsed = parse_args(args, options, syntax.usage);
  if (parsed.has("help")) {
    std::cout << syntax.usage << "\n" << syntax.help;
    return std::nullopt;
  }
  const std::string prefix = syntax.name.empty() ? "" : syntax.name + ": ";
  const std::vector<std::string>& given = parsed.positionals;
  if (given.size() < syntax.positionals.size()) throw UsageError(prefix + "missing " + syntax.positionals[given.size()], syntax.usage);
  if (const std::size_t most = syntax.positionals.size() + syntax.optional_positionals; given.size() > most)
    throw UsageError(prefix + "unexpected argument " + given[most], syntax.usage);
  for (const OptionSpec& option : syntax.options)
    if (!option.required.empty() && !parsed.has(option.name))
      throw UsageError(prefix + "missing --" + option.name + " " + option.required, syntax.usage);
  return parsed;
}

}  // namespace handrig::app

#pragma once
// Command-line parsing shared by the subcommands: `--name VALUE`, `--name=VALUE`, flags,
// positional arguments and `--` (everything after it is positional). A subcommand states its
// command line once (CommandSyntax); parse_command answers --help and refuses a missing or extra
// positional argument and a missing required option, with the same messages for every command.
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace handrig::app {

/// Bad usage (unknown command or option, a missing or extra argument): the command line prints the
/// message and `usage`, and exits with status 2.
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& message, std::string usage) : std::runtime_error(message), usage_(std::move(usage)) {}
  const std::string& usage() const { return usage_; }

 private:
  std::string usage_;
};

/// One option a subcommand accepts, e.g. {"out", true} for `--out FILE`.
struct OptionSpec {
  std::string name;  ///< without the leading `--`
  bool takes_value = false;
  bool repeatable = false;  ///< may be given several times (each value kept, in order)
  /// Non-empty: the option must be given, and this names its value in the error, e.g. "OUT.obj"
  /// for "deform: missing --out OUT.obj".
  std::string required = {};
};

/// The arguments of one subcommand after parsing.
class ParsedArgs {
 public:
  std::vector<std::string> positionals;

  bool has(const std::string& name) const;
  /// The value of option `name`, if given.
  std::optional<std::string> value(const std::string& name) const;
  /// Every value of a repeatable option, in order.
  std::vector<std::string> values(const std::string& name) const;

  /// Records option `name` (with its value, empty for flags).
  void add(const std::string& name, const std::string& value);

 private:
  std::vector<std::pair<std::string, std::string>> options_;
};

/// `text`, all of it, as a number keeping dffd/number_limits.h (finite, at most 1e12 in
/// magnitude) / an integer; nullopt otherwise.
std::optional<double> parse_number(std::string_view text);
std::optional<int> parse_int(std::string_view text);
/// `text` as "WIDTHxHEIGHT" with both in [min, max]; nullopt otherwise.
std::optional<std::pair<int, int>> parse_size(std::string_view text, int min, int max);

/// Parses `args` (the words after the subcommand's name) against `spec`. Throws UsageError
/// (carrying `usage`) for an unknown option, a missing value, a value given to a flag, or a
/// non-repeatable option given twice.
ParsedArgs parse_args(std::span<const std::string> args, std::span<const OptionSpec> spec, const std::string& usage);

/// What a subcommand states once about its command line.
struct CommandSyntax {
  std::string name;   ///< e.g. "deform": the prefix of its usage errors ("" for none: the editor)
  std::string usage;  ///< e.g. "usage: handrig deform JOB.json --out OUT.obj\n", shown with every usage error
  std::string help;   ///< what `--help` prints after the usage and a blank line; "" for no --help option
  std::vector<OptionSpec> options;       ///< without --help (added when there is a help text)
  std::vector<std::string> positionals;  ///< the required positional arguments' names, e.g. {"RIG.json"}
  std::size_t optional_positionals = 0;  ///< how many more may follow them
};

/// parse_args against `syntax`, then --help answered: the usage and the help printed to stdout and
/// nullopt returned (the command then exits with 0). Otherwise the positional arguments are
/// counted and the required options checked, in that order; UsageError (carrying the usage)
/// "NAME: missing RIG.json", "NAME: unexpected argument WORD" or "NAME: missing --out OUT.obj".
std::optional<ParsedArgs> parse_command(std::span<const std::string> args, const CommandSyntax& syntax);

}  // namespace handrig::app

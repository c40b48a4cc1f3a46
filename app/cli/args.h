#pragma once
// Minimal argument parsing shared by the subcommands: flags, options with a value, positionals.
#include <cctype>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace spheremorph::cli {

// Thrown for malformed command lines; the subcommand prints it with its usage and exits 1.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parsed command line of one subcommand.
class Args {
public:
  // `flags`: options without a value (e.g. "--repair"); `options`: options taking one value
  // ("--json"; an option may repeat, see all()). "--help"/"-h" are always accepted.
  Args(const std::vector<std::string>& args, const std::set<std::string>& flags,
       const std::set<std::string>& options) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "--help" || a == "-h") {
        help_ = true;
      } else if (flags.count(a)) {
        flags_.insert(a);
      } else if (options.count(a)) {
        if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
        values_[a].push_back(args[++i]);
      } else if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && std::isdigit(static_cast<unsigned char>(a[1])))) {
        throw UsageError("unknown option " + a);
      } else {
        positional_.push_back(a);
      }
    }
  }
  [[nodiscard]] bool help() const { return help_; }
  [[nodiscard]] bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  // The last value given for an option, if any.
  [[nodiscard]] std::optional<std::string> value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second.back();
  }
  // Every value given for a repeatable option.
  [[nodiscard]] std::vector<std::string> all(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
  }
  // A numeric option, or `fallback` when absent; throws UsageError when not a number.
  [[nodiscard]] double number(const std::string& name, double fallback) const {
    auto v = value(name);
    if (!v) return fallback;
    try {
      std::size_t used = 0;
      const double d = std::stod(*v, &used);
      if (used != v->size()) throw std::invalid_argument("trailing");
      return d;
    } catch (const std::logic_error&) {
      throw UsageError("option " + name + " needs a number, got '" + *v + "'");
    }
  }
  [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }

private:
  bool help_ = false;
  std::set<std::string> flags_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

// Prints "spheremorph-cli COMMAND: why" and the command's help to stderr; returns exit code 1.
inline int usageError(const char* command, const std::string& why, const char* help) {
  std::fprintf(stderr, "spheremorph-cli %s: %s\n\n%s", command, why.c_str(), help);
  return 1;
}

// Parses a subcommand's arguments. Returns nothing, with the exit code in `exitCode`, when the
// command line is malformed (usage printed, 1) or asks for --help (help printed, 0).
inline std::optional<Args> parseCommand(const char* command, const char* help, const std::vector<std::string>& args,
                                        const std::set<std::string>& flags, const std::set<std::string>& options,
                                        int& exitCode) {
  try {
    Args parsed(args, flags, options);
    if (parsed.help()) {
      std::printf("%s", help);
      exitCode = 0;
      return std::nullopt;
    }
    return parsed;
  } catch (const UsageError& e) {
    exitCode = usageError(command, e.what(), help);
    return std::nullopt;
  }
}

} // namespace spheremorph::cli

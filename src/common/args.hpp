#pragma once
/// @file
/// Command-line options declared once: each declaration binds a field, gives its help text,
/// its default (the field's current value) and, for numbers, its range. The same declaration
/// yields parsing, `--help`, range errors, and `settings()`, the record of every value used,
/// which results and benchmark logs store.

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace corvid {

/// Raised for a bad command line; the CLI prints it with the usage and exits with kUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ArgParser {
 public:
  /// `command` is e.g. "corvid plan"; `description` is the first paragraph of --help.
  ArgParser(std::string command, std::string description);

  /// `--name` sets *target to true.
  void flag(const std::string& name, bool* target, const std::string& help);
  /// `--name VALUE`. `choices`, when non-empty, lists the accepted values.
  void option(const std::string& name, std::string* target, const std::string& help,
              std::vector<std::string> choices = {});
  void option(const std::string& name, double* target, const std::string& help, double lo,
              double hi);
  void option(const std::string& name, int* target, const std::string& help, int lo, int hi);
  void option(const std::string& name, long long* target, const std::string& help, long long lo,
              long long hi);
  /// A positional argument, in declaration order; optional ones must come last.
  void positional(const std::string& name, std::string* target, const std::string& help,
                  bool required = true);

  /// Parses argv[first..argc). Returns false when --help was given (help already printed to
  /// stdout). Throws UsageError with a precise message otherwise.
  bool parse(int argc, char** argv, int first = 1);
  /// Parses a vector of arguments (no program name).
  bool parse(const std::vector<std::string>& args);

  std::string help() const;
  /// Every declared option and positional with its value after parsing, in declaration order.
  std::vector<std::pair<std::string, std::string>> settings() const;
  /// True when the option was given explicitly on the command line.
  bool given(const std::string& name) const;

 private:
  struct Entry {
    std::string name;
    std::string help;
    std::string metavar;
    std::string defaultText;
    bool isFlag = false;
    bool isPositional = false;
    bool required = false;
    bool given = false;
    std::function<void(const std::string&)> set;
    std::function<std::string()> get;
  };
  Entry& add(Entry e);
  Entry* find(const std::string& name);

  std::string command_;
  std::string description_;
  std::vector<Entry> entries_;
};

}  // namespace corvid

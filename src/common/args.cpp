#include "common/args.hpp"

#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace corvid {

namespace {

std::string formatDouble(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double parseDouble(const std::string& name, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw UsageError("--" + name + " expects a number, got '" + text + "'");
  return v;
}

long long parseInteger(const std::string& name, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw UsageError("--" + name + " expects a whole number, got '" + text + "'");
  return v;
}

template <class T>
void checkRange(const std::string& name, T v, T lo, T hi) {
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << "--" << name << " must lie in [" << lo << ", " << hi << "], got " << v;
    throw UsageError(s.str());
  }
}

}  // namespace

ArgParser::ArgParser(std::string command, std::string description)
    : command_(std::move(command)), description_(std::move(description)) {
  flag("help", nullptr, "print this help and exit");
}

ArgParser::Entry& ArgParser::add(Entry e) {
  for (const auto& x : entries_)
    if (x.name == e.name) throw std::logic_error("option declared twice: " + e.name);
  entries_.push_back(std::move(e));
  return entries_.back();
}

ArgParser::Entry* ArgParser::find(const std::string& name) {
  for (auto& e : entries_)
    if (!e.isPositional && e.name == name) return &e;
  return nullptr;
}

void ArgParser::flag(const std::string& name, bool* target, const std::string& help) {
  Entry e;
  e.name = name;
  e.help = help;
  e.isFlag = true;
  e.set = [target](const std::string&) {
    if (target) *target = true;
  };
  e.get = [target] { return target && *target ? std::string("true") : std::string("false"); };
  add(std::move(e));
}

void ArgParser::option(const std::string& name, std::string* target, const std::string& help,
                       std::vector<std::string> choices) {
  Entry e;
  e.name = name;
  e.help = help;
  e.metavar = "VALUE";
  if (!choices.empty()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
    e.metavar = list;
  }
  e.defaultText = *target;
  e.set = [name, target, choices](const std::string& v) {
    if (!choices.empty()) {
      bool ok = false;
      for (const auto& c : choices) ok = ok || c == v;
      if (!ok) {
        std::string list;
        for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
        throw UsageError("--" + name + " takes one of " + list + ", got '" + v + "'");
      }
    }
    *target = v;
  };
  e.get = [target] { return *target; };
  add(std::move(e));
}

void ArgParser::option(const std::string& name, double* target, const std::string& help,
                       double lo, double hi) {
  Entry e;
  e.name = name;
  e.help = help + " [" + formatDouble(lo) + ", " + formatDouble(hi) + "]";
  e.metavar = "X";
  e.defaultText = formatDouble(*target);
  e.set = [name, target, lo, hi](const std::string& v) {
    double x = parseDouble(name, v);
    checkRange(name, x, lo, hi);
    *target = x;
  };
  e.get = [target] { return formatDouble(*target); };
  add(std::move(e));
}

void ArgParser::option(const std::string& name, long long* target, const std::string& help,
                       long long lo, long long hi) {
  Entry e;
  e.name = name;
  e.help = help + " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  e.metavar = "N";
  e.defaultText = std::to_string(*target);
  e.set = [name, target, lo, hi](const std::string& v) {
    long long x = parseInteger(name, v);
    checkRange(name, x, lo, hi);
    *target = x;
  };
  e.get = [target] { return std::to_string(*target); };
  add(std::move(e));
}

void ArgParser::option(const std::string& name, int* target, const std::string& help, int lo,
                       int hi) {
  Entry e;
  e.name = name;
  e.help = help + " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  e.metavar = "N";
  e.defaultText = std::to_string(*target);
  e.set = [name, target, lo, hi](const std::string& v) {
    long long x = parseInteger(name, v);
    checkRange<long long>(name, x, lo, hi);
    *target = static_cast<int>(x);
  };
  e.get = [target] { return std::to_string(*target); };
  add(std::move(e));
}

void ArgParser::positional(const std::string& name, std::string* target, const std::string& help,
                           bool required) {
  Entry e;
  e.name = name;
  e.help = help;
  e.isPositional = true;
  e.required = required;
  e.set = [target](const std::string& v) { *target = v; };
  e.get = [target] { return *target; };
  add(std::move(e));
}

bool ArgParser::parse(int argc, char** argv, int first) {
  std::vector<std::string> args;
  for (int i = first; i < argc; ++i) args.emplace_back(argv[i]);
  return parse(args);
}

bool ArgParser::parse(const std::vector<std::string>& args) {
  std::vector<Entry*> positionals;
  for (auto& e : entries_)
    if (e.isPositional) positionals.push_back(&e);
  size_t nextPositional = 0;
  bool onlyPositionals = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!onlyPositionals && a == "--") {
      onlyPositionals = true;
      continue;
    }
    if (!onlyPositionals && a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), value;
      bool hasValue = false;
      auto eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        hasValue = true;
      }
      if (name == "help") {
        std::cout << help();
        return false;
      }
      Entry* e = find(name);
      if (!e) throw UsageError("unknown option --" + name + " (see " + command_ + " --help)");
      if (e->isFlag) {
        if (hasValue) throw UsageError("--" + name + " takes no value");
      } else if (!hasValue) {
        if (i + 1 >= args.size()) throw UsageError("--" + name + " expects a value");
        value = args[++i];
      }
      e->set(value);
      e->given = true;
      continue;
    }
    if (nextPositional >= positionals.size())
      throw UsageError("unexpected argument '" + a + "' (see " + command_ + " --help)");
    positionals[nextPositional]->set(a);
    positionals[nextPositional]->given = true;
    ++nextPositional;
  }
  for (size_t k = nextPositional; k < positionals.size(); ++k)
    if (positionals[k]->required)
      throw UsageError("missing argument " + positionals[k]->name + " (see " + command_ +
                       " --help)");
  return true;
}

std::string ArgParser::help() const {
  std::ostringstream s;
  s << "usage: " << command_;
  for (const auto& e : entries_)
    if (e.isPositional) s << (e.required ? " " : " [") << e.name << (e.required ? "" : "]");
  s << " [options]\n\n" << description_ << "\n";
  bool any = false;
  for (const auto& e : entries_)
    if (e.isPositional) {
      if (!any) s << "\narguments:\n";
      any = true;
      s << "  " << e.name << "\n      " << e.help << "\n";
    }
  s << "\noptions:\n";
  for (const auto& e : entries_) {
    if (e.isPositional) continue;
    s << "  --" << e.name;
    if (!e.isFlag) s << " " << e.metavar;
    s << "\n      " << e.help;
    if (!e.isFlag && !e.defaultText.empty()) s << " (default: " << e.defaultText << ")";
    s << "\n";
  }
  return s.str();
}

std::vector<std::pair<std::string, std::string>> ArgParser::settings() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : entries_)
    if (e.name != "help") out.emplace_back(e.name, e.get());
  return out;
}

bool ArgParser::given(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.given;
  return false;
}

}  // namespace corvid

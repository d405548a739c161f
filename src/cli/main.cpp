#include <algorithm>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "common/exit_codes.hpp"

namespace corvid::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

Registrar::Registrar(const char* name, const char* summary, CommandFn fn) {
  auto& all = commands();
  all.push_back({name, summary, fn});
  std::sort(all.begin(), all.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
}

}  // namespace corvid::cli

namespace {

void printUsage(std::ostream& out) {
  out << "usage: corvid COMMAND [arguments] [options]\n\n"
         "corvid plans sequential manipulation with physics by Logic-Geometric Programming.\n"
         "Run `corvid COMMAND --help` for the options of a command.\n\ncommands:\n";
  for (const auto& c : corvid::cli::commands())
    out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ')
        << c.summary << "\n";
  out << "\nexit codes: 0 success, 1 plan invalid, 2 usage, 3 input error, 4 unsupported,\n"
         "10 unsolvable, 11 no plan (incomplete), 12 timeout, 13 out of memory,\n"
         "20 external planner failure, 30 internal error\n";
}

}  // namespace

int main(int argc, char** argv) {
  using corvid::ExitCode;
  using corvid::toInt;
  if (argc < 2) {
    printUsage(std::cerr);
    return toInt(ExitCode::kUsage);
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "corvid " << CORVID_VERSION << "\n";
    return 0;
  }
  for (const auto& c : corvid::cli::commands()) {
    if (c.name != name) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const corvid::UsageError& e) {
      std::cerr << "corvid " << name << ": " << e.what() << "\n";
      return toInt(ExitCode::kUsage);
    } catch (const corvid::InputError& e) {
      std::cerr << e.what() << "\n";
      return toInt(e.code());
    } catch (const std::bad_alloc&) {
      std::cerr << "corvid " << name << ": out of memory\n";
      return toInt(ExitCode::kOutOfMemory);
    } catch (const std::exception& e) {
      std::cerr << "corvid " << name << ": internal error: " << e.what() << "\n";
      return toInt(ExitCode::kInternalError);
    }
  }
  std::cerr << "corvid: unknown command '" << name << "'\n\n";
  printUsage(std::cerr);
  return toInt(ExitCode::kUsage);
}

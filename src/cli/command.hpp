#pragma once
/// @file
/// Subcommands of the `corvid` executable register themselves here: a file
/// `src/cli/cmd_NAME.cpp` defines `int run(int argc, char** argv)` and adds one line
/// `CORVID_COMMAND(NAME, "summary", run);`. argv[0] is the subcommand name. The runner
/// maps exceptions to the shared exit codes, so commands may throw InputError/UsageError.

#include <string>
#include <vector>

namespace corvid::cli {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  std::string name;
  std::string summary;
  CommandFn run;
};

/// All registered commands, sorted by name.
std::vector<Command>& commands();

struct Registrar {
  Registrar(const char* name, const char* summary, CommandFn fn);
};

}  // namespace corvid::cli

#define CORVID_COMMAND_CAT2(a, b) a##b
#define CORVID_COMMAND_CAT(a, b) CORVID_COMMAND_CAT2(a, b)
#define CORVID_COMMAND(name, summary, fn)                                              \
  static ::corvid::cli::Registrar CORVID_COMMAND_CAT(corvidCommand_, __LINE__)(#name, \
                                                                               summary, fn)

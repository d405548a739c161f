#pragma once
/// @file
/// Source locations and the input errors every front end (PDDL, scenes, plans, URDF) raises.
/// Messages print as `file:line:column: error: what` so editors can jump to them.

#include <stdexcept>
#include <string>

#include "common/exit_codes.hpp"

namespace corvid {

/// A position in an input file; line and column are 1-based, 0 means "unknown".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  /// "file:line:col", "file:line" or "file" depending on what is known.
  std::string str() const;
};

/// Raised for bad input. Carries the location and the exit code the CLI should return
/// (kInputError, or kUnsupported for constructs corvid does not handle).
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& what,
             ExitCode code = ExitCode::kInputError);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  ExitCode code() const { return code_; }

 private:
  SourceLocation where_;
  std::string message_;
  ExitCode code_;
};

/// Raised when a file cannot be opened or read.
InputError fileError(const std::string& path, const std::string& why);

/// Reads a whole file; throws InputError naming the file when it cannot.
std::string readFile(const std::string& path);

/// Writes `content` to `path` atomically: a temporary file in the same folder, then rename.
/// Throws std::runtime_error naming the path on failure; never leaves a half-written `path`.
void writeFileAtomic(const std::string& path, const std::string& content);

}  // namespace corvid

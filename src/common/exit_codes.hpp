#pragma once
/// @file
/// The one table of exit codes shared by every corvid subcommand and by the scripts that drive
/// corvid (in the spirit of Fast Downward's driver/returncodes.py). Scripts must use these
/// numbers, never their own.

namespace corvid {

enum class ExitCode : int {
  kSuccess = 0,           ///< plan found / plan valid / check passed
  kPlanInvalid = 1,       ///< `corvid validate`/`verify`: the plan or trajectory fails a check
  kUsage = 2,             ///< bad command line
  kInputError = 3,        ///< malformed or inconsistent input file (file:line:col reported)
  kUnsupported = 4,       ///< input uses a construct corvid does not support (said plainly)
  kUnsolvable = 10,       ///< the task was proved to have no solution
  kNoPlanIncomplete = 11, ///< search ended without a plan, but did not prove unsolvability
  kTimeout = 12,          ///< time limit reached without a plan
  kOutOfMemory = 13,      ///< memory limit reached without a plan
  kExternalFailure = 20,  ///< an external planner crashed or misbehaved
  kInternalError = 30,    ///< a bug in corvid: please report it
};

inline int toInt(ExitCode c) { return static_cast<int>(c); }

/// Stable lowercase name of an exit code, e.g. "timeout"; used in logs and summaries.
inline const char* exitCodeName(ExitCode c) {
  switch (c) {
    case ExitCode::kSuccess: return "success";
    case ExitCode::kPlanInvalid: return "plan-invalid";
    case ExitCode::kUsage: return "usage";
    case ExitCode::kInputError: return "input-error";
    case ExitCode::kUnsupported: return "unsupported";
    case ExitCode::kUnsolvable: return "unsolvable";
    case ExitCode::kNoPlanIncomplete: return "no-plan";
    case ExitCode::kTimeout: return "timeout";
    case ExitCode::kOutOfMemory: return "out-of-memory";
    case ExitCode::kExternalFailure: return "external-failure";
    case ExitCode::kInternalError: return "internal-error";
  }
  return "unknown";
}

}  // namespace corvid

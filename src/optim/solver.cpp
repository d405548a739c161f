#include "optim/solver.hpp"

#include <IpIpoptApplication.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>
#include <time.h>

#include "optim/ipopt_adapter_internal.hpp"

#ifdef CORVID_IPOPT_MONOTONIC_TIMERS
#include <IpUtils.hpp>
#include <time.h>

// Ipopt 3.11 times every sub-task of an iteration with CpuTime() and SysTime(), each a
// getrusage system call: about 400 per iteration, measured as 30 % of a 6-iteration P1 solve
// on this virtual machine. libipopt calls them through its PLT, so these definitions in the
// executable take their place: a monotonic clock read in user space (vDSO) and no system
// time. Ipopt's own timing statistics then measure wall time; SolverOptions::timeLimit is
// checked by the adapter on the thread's CPU clock, once per iteration.
namespace Ipopt {
Number CpuTime() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<Number>(t.tv_sec) + 1e-9 * static_cast<Number>(t.tv_nsec);
}
Number SysTime() { return 0.0; }
}  // namespace Ipopt
#endif

#ifdef CORVID_MUMPS_SKIP_SAVE_SIZE
#include <cstdint>

// MUMPS 5.5 works out, on every call (each factorisation and each solve), how large a file
// its save feature (JOB = 7) would write: a walk over its whole instance structure that
// compares field names as Fortran strings. The sizes only fill RINFO(7:8), RINFOG(17:18)
// and KEEP8(55:58), which Ipopt never reads; nothing here saves a MUMPS instance. libdmumps
// calls the routine through its PLT, so this definition in the executable takes its place.
// Measured (corvid_bench_pathopt, same binary with and without): P1 3.70 -> 2.75 ms, P2
// 9.25 -> 7.36 ms, P3 5-6 % faster, identical iterates (docs/pathopt.md, session 10).
// CMake defines the macro only where libdmumps_seq has this routine
// (CORVID_MUMPS_SKIP_SAVE_SIZE).
extern "C" void __dmumps_save_restore_MOD_dmumps_compute_memory_save(void* /*id*/,
                                                                     std::int64_t* fileSize,
                                                                     std::int64_t* structSize) {
  *fileSize = 0;
  *structSize = 0;
}
#endif

namespace corvid::optim {

double threadCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}


std::string SolverOptions::validate() const {
  std::ostringstream out;
  if (maxIterations <= 0) out << "maxIterations must be positive (is " << maxIterations << "). ";
  if (!(tolerance > 0)) out << "tolerance must be positive. ";
  if (!(constraintTolerance > 0)) out << "constraintTolerance must be positive. ";
  if (!(acceptableTolerance >= tolerance))
    out << "acceptableTolerance must be at least tolerance. ";
  if (acceptableIterations < 0) out << "acceptableIterations must be >= 0. ";
  if (!(muInit > 0)) out << "muInit must be positive. ";
  if (printLevel < 0 || printLevel > 12) out << "printLevel must be in 0..12. ";
  if (linearSolver.empty()) out << "linearSolver must be named. ";
  if (mumpsMemoryPercent < 0) out << "mumpsMemoryPercent must be >= 0. ";
  if (mumpsPivotOrder < 0 || mumpsPivotOrder > 7 || mumpsPivotOrder == 1)
    out << "mumpsPivotOrder must be 0 or 2..7. ";
  for (const auto& [name, value] : ipoptOptions)
    if (name.empty()) out << "ipoptOptions has an option without a name. ";
  if (std::isnan(timeLimit)) out << "timeLimit is NaN. ";
  if (stallIterations < 0) out << "stallIterations must be >= 0. ";
  if (progressIterations < 0) out << "progressIterations must be >= 0. ";
  if (keptPatience < 0) out << "keptPatience must be >= 0. ";
  if (!(progressFactor > 0 && progressFactor <= 1)) out << "progressFactor must be in (0, 1]. ";
  for (const auto& [iteration, violation] : violationSchedule)
    if (iteration < 0 || !(violation >= 0))
      out << "violationSchedule entries need an iteration >= 0 and a violation >= 0. ";
  if (!(stallRelativeDecrease >= 0)) out << "stallRelativeDecrease must be >= 0. ";
  if (!(stallConstraintTolerance > 0)) out << "stallConstraintTolerance must be positive. ";
  std::string s = out.str();
  if (!s.empty()) s.pop_back();
  return s;
}

const char* solverStatusName(SolverStatus s) {
  switch (s) {
    case SolverStatus::kConverged: return "converged";
    case SolverStatus::kInfeasible: return "infeasible";
    case SolverStatus::kIterationLimit: return "iteration-limit";
    case SolverStatus::kTimeLimit: return "time-limit";
    case SolverStatus::kNumericalFailure: return "numerical-failure";
    case SolverStatus::kInvalidProblem: return "invalid-problem";
  }
  return "?";
}

std::string SolverResult::briefReport() const {
  std::ostringstream out;
  out << solverStatusName(status) << ": cost " << cost << ", violation eq " << violation.equalitySum
      << " ineq " << violation.inequalitySum << ", " << iterations << " iterations, " << seconds
      << " s";
  return out.str();
}

std::string SolverResult::fullReport() const {
  std::ostringstream out;
  out << briefReport() << "\n"
      << "  message: " << message << "\n"
      << "  variables " << numVariables << ", cost rows " << numCostRows << ", equalities "
      << numEqualities << ", inequalities " << numInequalities << "\n"
      << "  jacobian nonzeros " << jacobianNonzeros << ", hessian nonzeros " << hessianNonzeros
      << "\n"
      << "  max |h| " << violation.equalityMax << ", max g+ " << violation.inequalityMax << "\n";
  return out.str();
}

namespace {

SolverStatus mapStatus(Ipopt::ApplicationReturnStatus s, bool timedOut) {
  using namespace Ipopt;
  switch (s) {
    case Solve_Succeeded:
    case Solved_To_Acceptable_Level:
    case Feasible_Point_Found:
      return SolverStatus::kConverged;
    case Infeasible_Problem_Detected:
      return SolverStatus::kInfeasible;
    case Maximum_Iterations_Exceeded:
      return SolverStatus::kIterationLimit;
    case Maximum_CpuTime_Exceeded:
      return SolverStatus::kTimeLimit;
    case User_Requested_Stop:
      return timedOut ? SolverStatus::kTimeLimit : SolverStatus::kNumericalFailure;
    case Invalid_Problem_Definition:
    case Invalid_Option:
    case Not_Enough_Degrees_Of_Freedom:
      return SolverStatus::kInvalidProblem;
    default:
      return SolverStatus::kNumericalFailure;
  }
}

const char* statusMessage(Ipopt::ApplicationReturnStatus s) {
  using namespace Ipopt;
  switch (s) {
    case Solve_Succeeded: return "Solve_Succeeded";
    case Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Diverging_Iterates: return "Diverging_Iterates";
    case User_Requested_Stop: return "User_Requested_Stop";
    case Feasible_Point_Found: return "Feasible_Point_Found";
    case Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Restoration_Failed: return "Restoration_Failed";
    case Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Invalid_Option: return "Invalid_Option";
    case Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt_Internal_Error";
  }
}

/// Sets one option by its registered type; empty on success, else why not.
std::string setIpoptOption(Ipopt::IpoptApplication& app, const std::string& name,
                           const std::string& value) {
  Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(reg)) return "unknown Ipopt option '" + name + "'";
  Ipopt::OptionsList& o = *app.Options();
  bool ok = false;
  try {
    size_t used = 0;
    switch (reg->Type()) {
      case Ipopt::OT_Integer: {
        const int v = std::stoi(value, &used);
        ok = used == value.size() && o.SetIntegerValue(name, v);
        break;
      }
      case Ipopt::OT_Number: {
        const double v = std::stod(value, &used);
        ok = used == value.size() && o.SetNumericValue(name, v);
        break;
      }
      default:
        ok = o.SetStringValue(name, value);
        break;
    }
  } catch (const std::exception&) {
    ok = false;
  }
  return ok ? "" : "Ipopt option '" + name + "' does not accept '" + value + "'";
}

}  // namespace

SolverResult solve(const Problem& problem, const Eigen::VectorXd& x0,
                   const SolverOptions& options, const Multipliers* warm) {
  const auto start = std::chrono::steady_clock::now();
  SolverResult result;
  result.numVariables = problem.numVariables();
  result.numCostRows = problem.structure(TermKind::kCost).rows;
  result.numEqualities = problem.structure(TermKind::kEquality).rows;
  result.numInequalities = problem.structure(TermKind::kInequality).rows;
  result.x = x0;
  const std::string invalid = options.validate();
  if (!invalid.empty() || x0.size() != problem.numVariables()) {
    result.status = SolverStatus::kInvalidProblem;
    result.message = !invalid.empty() ? invalid
                                      : "x0 has " + std::to_string(x0.size()) +
                                            " entries, the problem " +
                                            std::to_string(problem.numVariables());
    return result;
  }

  Ipopt::SmartPtr<internal::IpoptAdapter> nlp = new internal::IpoptAdapter(problem, x0, options, warm);
  result.jacobianNonzeros = nlp->jacobianNonzeros();
  result.hessianNonzeros = nlp->hessianNonzeros();

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", options.printLevel);
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("max_iter", options.maxIterations);
  o.SetNumericValue("tol", options.tolerance);
  o.SetNumericValue("constr_viol_tol", options.constraintTolerance);
  o.SetNumericValue("acceptable_tol", options.acceptableTolerance);
  o.SetNumericValue("acceptable_constr_viol_tol", 10 * options.constraintTolerance);
  o.SetIntegerValue("acceptable_iter", options.acceptableIterations);
  o.SetStringValue("nlp_scaling_method", options.gradientScaling ? "gradient-based" : "none");
  o.SetNumericValue("mu_init", options.muInit);
  o.SetStringValue("mu_strategy", options.adaptiveMu ? "adaptive" : "monotone");
  o.SetStringValue("linear_solver", options.linearSolver);
  if (options.linearSolver == "mumps") {
    o.SetIntegerValue("mumps_mem_percent", options.mumpsMemoryPercent);
    o.SetIntegerValue("mumps_pivot_order", options.mumpsPivotOrder);
  }
  o.SetStringValue("hessian_approximation",
                   options.hessian == HessianMode::kGaussNewton ? "exact" : "limited-memory");
  if (options.warmStart && warm) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-6);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
  }

  for (const auto& [name, value] : options.ipoptOptions) {
    std::string why = setIpoptOption(*app, name, value);
    if (!why.empty()) {
      result.status = SolverStatus::kInvalidProblem;
      result.message = why;
      return result;
    }
  }

  // Sequential MUMPS keeps state in module variables (its load balancing, DMUMPS_LOAD): two
  // factorisations in two threads of one process crash it. Solves in threads therefore take
  // turns; parallel solves need processes (lgp::SearchOptions::processes, the default).
  static std::mutex mumpsMutex;
  std::unique_lock<std::mutex> turn(mumpsMutex, std::defer_lock);
  if (options.linearSolver == "mumps") turn.lock();
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  if (turn.owns_lock()) turn.unlock();
  result.status = mapStatus(status, nlp->timedOut());
  result.message = statusMessage(status);
  if (status == Ipopt::User_Requested_Stop && nlp->stalled()) {
    result.status = SolverStatus::kConverged;
    result.message = "feasible, objective stalled";
  }
  if (status == Ipopt::User_Requested_Stop && nlp->noProgress()) {
    result.status = SolverStatus::kInfeasible;
    result.message = "violation stalled";
  }
  if (status == Ipopt::User_Requested_Stop && nlp->aboveSchedule()) {
    result.status = SolverStatus::kInfeasible;
    result.message = "violation above schedule";
  }
  if (status == Ipopt::User_Requested_Stop && nlp->keptPatienceOut()) {
    result.status = SolverStatus::kInfeasible;
    result.message = "none better in " + std::to_string(options.keptPatience) + " iterations";
  }
  result.iterations = nlp->iterations();
  if (nlp->hasFinal()) {
    result.x = nlp->finalX();
    result.multipliers = nlp->finalMultipliers();
  }
  auto evaluateAt = [&](const Eigen::VectorXd& x) {
    result.x = x;
    if (!result.x.allFinite()) return false;
    Evaluation e;
    try {
      problem.evaluate(result.x, e);
      result.cost = e.objective;
      result.violation = violation(e);
    } catch (const std::exception& ex) {
      result.status = SolverStatus::kNumericalFailure;
      result.message += std::string("; final evaluation failed: ") + ex.what();
      return false;
    }
    return true;
  };
  const bool finalOk = evaluateAt(result.x);
  if (options.keepFeasibleSum > 0 && nlp->keptIteration() >= 0 &&
      (!finalOk || nlp->keptPatienceOut() ||
       result.violation.equalitySum + result.violation.inequalitySum > options.keepFeasibleSum)) {
    const double left = finalOk ? result.violation.equalitySum + result.violation.inequalitySum
                                : std::numeric_limits<double>::quiet_NaN();
    if (evaluateAt(nlp->keptX())) {
      char note[200];
      std::snprintf(note, sizeof note,
                    nlp->keptPatienceOut()
                        ? "feasible iterate kept (iteration %d; %s, the last at violation %.3g)"
                        : "feasible iterate kept (iteration %d; the solve ended %s at violation %.3g)",
                    nlp->keptIteration(), result.message.c_str(), left);
      result.status = SolverStatus::kConverged;
      result.message = note;
      result.multipliers = Multipliers();
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace corvid::optim

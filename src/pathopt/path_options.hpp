#pragma once
/// @file
/// Settings of the path problem and of its bounds P1-P3 (seed Sec. IV-V), with defaults and
/// a validator. Units are SI: metres, seconds, kilograms, radians.

#include <cmath>
#include <string>

#include "optim/solver.hpp"

namespace corvid::pathopt {

struct PathOptions {
  // --- timing --------------------------------------------------------------------------
  /// P3 slices per phase (one action per phase). Action j switches at slice S(j+1)-1; the
  /// path ends S/2 slices (at least 2) after the last switch.
  int slicesPerPhase = 20;
  /// A P3 that ends infeasible with a total violation below finerPathViolation is solved
  /// once more from the same P2 at this many slices per phase (0 or not above
  /// slicesPerPhase: never); when that one is feasible, the result has its slice count.
  /// 30 (session 18): RSS'18 p6's only P3-feasible plan is found this way, and p3's held
  /// stick hitSlides; skeleton benchmark +2 of 64 at 1.06x the P3 seconds.
  int finerPathSlices = 30;
  double finerPathViolation = 0.2;
  /// Physical duration of one phase in seconds; dt = phaseDuration / slicesPerPhase.
  double phaseDuration = 0.5;
  /// P2/P1: time between the slice just before and just after a switch, as a fraction of a
  /// phase (the original used 2 %).
  double switchGapFraction = 0.02;

  // --- physics -------------------------------------------------------------------------
  double gravity = 9.81;  ///< m/s^2, along -z of the world
  double insideMargin = 0.02;  ///< inside: margin to every face of the object's box (m)
  double aboveMargin = 0.02;   ///< above: margin to every edge of the support's top (m)
  /// Slides with spin: a struck object slides as a rigid body, its centre of mass at constant
  /// velocity and its spin about the support's normal constant, both changed at an impulse
  /// by the impulse and its moment about the centre of mass (Euler's equation about the
  /// normal, with the body's moment of inertia from its shapes). Off: slides translate
  /// without turning and the impulse's moment is ignored (the model of sessions 4-15, the
  /// default: it finds more solutions, docs/pathopt.md). P3 only models the moment; P2 lets
  /// a hit start any spin (a relaxation). docs/pathopt.md, "Session 16".
  bool slideSpin = false;
  /// Where an impulse's moment spins a body, its point of action lies within both bodies
  /// inflated by this much (m; ContactPatch): anywhere on a flat contact, within about
  /// sqrt(2 r tolerance) of a rounded one's touching point (4.5 mm for r = 1 cm).
  double contactPatchTolerance = 1e-3;
  /// push: largest angle (rad) between the contact normal (from the pushed object to the
  /// pusher) and the backward push direction -d, in the vertical plane through d: the
  /// pusher must touch the object from behind, not from above (a normal along the support's
  /// normal satisfies "no component across d" for every d and pushes nothing). In [0, pi/2].
  /// pi/3 (the default since session 13): a frictionless contact whose normal is 60 degrees
  /// above the horizontal still moves an object whose friction on the table is below
  /// tan(30 deg) = 0.58; `corvid verify` checks it. pi/2 only asks c . d <= 0, the model
  /// until session 12, under which pushes touched their ball from above at 50-90 degrees
  /// (docs/pathopt.md, "Pushes" and "Session 13").
  double pushNormalCone = M_PI / 3;

  // --- costs ---------------------------------------------------------------------------
  /// Control cost weight: w * integral of |qdd|^2 dt over the robot joints (P3). P1/P2 use
  /// the minimum of that integral over rest-to-rest moves, 12 |dq|^2 / T^3, per gap.
  double accelerationWeight = 1.0;
  /// Homing: w * integral of |q - q0|^2 dt over the robot joints.
  double homingWeight = 0.01;
  /// w * |x - x_init|^2 over every non-robot decision variable (object joints, impulse
  /// magnitudes): keeps directions that only inequalities touch (a free object near the
  /// table) from drifting in the interior-point iterations. Small enough not to matter for
  /// costs (1e-2 per m^2).
  double regularisationWeight = 1e-2;

  // --- constraints ---------------------------------------------------------------------
  bool collisionAvoidance = true;  ///< signed distance >= collisionMargin for pairs not meant to touch
  double collisionMargin = 0.0;    ///< m
  /// P2: a body that slides or flies between the two keyframes of a phase keeps clear of
  /// the other bodies (not the robot's) along the whole slide or arc, not only at them.
  /// The rows are added when a feasible P2 is checked at its solution, for the pairs that
  /// come within collisionCandidateDistance there, and the solve goes on with them where
  /// one is violated (solveBound; docs/pathopt.md, "Session 18").
  bool sweptCollisions = true;
  /// m: the swept rows let a body sink this far into another (the rows approximate an arc
  /// by chords; `corvid verify` tolerates 1 cm of interpenetration).
  double sweptCollisionSlack = 0.005;
  /// Pairs enter the program at a slice when their distance at the initial guess is below
  /// this (m): the broad phase's boxes propose them, the exact distance decides (until
  /// session 12 the boxes alone did, and 65 % of the rows of the grasp-place benchmark were
  /// pairs farther apart, such as two links of the idle arm 0.25-0.64 m apart).
  double collisionCandidateDistance = 0.15;
  /// Smooth P3 (off by default: see docs/pathopt.md, "Corner rows, the rest term and the
  /// warm-start bound push"). In P3, pairs of shapes whose cores both have corners (boxes,
  /// capsules) are kept apart by the clearance of each core corner near the other shape (one
  /// smooth row per corner) instead of by their distance, whose gradient jumps when faces or
  /// edges lie parallel (a box lifted off a table: Ipopt cycles there). Their whole-shape
  /// distance stays a row, relaxed by collisionVertexSlack (m), so that crossing edges,
  /// which no corner sees, still cannot pass through each other. P1 and P2 always keep the
  /// exact distance: their solves start from arbitrary points (restarts, contact-side
  /// guides) and, with corner rows, let a held stick's tip pass through the table plate,
  /// whose core is flat (RSS'18 p1). On the puzzles the relaxed row let struck sticks sink
  /// 8 cm into the table plate (RSS'18 p4).
  bool collisionVertexRows = false;
  double collisionVertexSlack = 3e-3;
  /// A corner gets its row when it is nearer than this to the other shape at the initial
  /// guess (m). Measured on the grasp-place benchmark: 0.02 m gave 26 / 23 / 47 P3
  /// iterations at 10 / 20 / 40 slices per phase, 0.15 m 28 / 34 / 65 at 1.8x the cost per
  /// iteration (more rows in the KKT system).
  double collisionCornerDistance = 0.02;
  bool jointLimits = true;  ///< robot joint limits as variable bounds

  // --- solving -------------------------------------------------------------------------
  /// P3 starts from its P2 point, which sits on active bounds and inequalities: Ipopt's
  /// bound_push and bound_frac (how far a start is moved into the interior, 1e-2 by default)
  /// are set to this for P3 solves when positive (0: Ipopt's default; 1e-4 with the smooth
  /// P3 options above: 19 / 24 / 27 / 35 iterations at 10 / 20 / 30 / 40 slices per phase on
  /// the grasp-place benchmark, against 26 / 23 / 36 / 63 with the default).
  double pathBoundPush = 0;
  /// P3's control cost also prices the acceleration one slice past the end, with the robot
  /// at rest from there on: the path stops as it started (off by default, as above).
  bool pathToRest = false;
  /// A bound is feasible when its total violation (sum |h| + sum max(0, g)) is below this.
  double feasibilityTolerance = 1e-3;
  /// Every bound solve keeps its best iterate within half the feasibility tolerance and
  /// returns it when it ends farther off (optim::SolverOptions::keepFeasibleSum).
  bool keepFeasibleIterate = true;
  /// P3's switch rule holds the switching object's angular velocity as well as its linear
  /// one (internal::AngularAcceleration): a grasped object does not start to turn at the
  /// grasp slice (where it is then held fixed to its new parent: not at a release into
  /// flight, which has no spin). Off: the linear rule only (sessions 1-12).
  bool angularSwitchRule = true;
  /// Limit per bound solve in CPU seconds of the solving thread (P3 with its P2
  /// initialisation counts once; restarts and fallbacks share it): outcomes do not depend
  /// on the machine's load. BoundResult::seconds reports wall time.
  double timeLimit = 10.0;
  /// Ipopt settings (the time limit above overrides solver.timeLimit). Defaults here:
  /// adaptive barrier update (fewer iterations on the physics scenes), the damping of
  /// two-cycles (P3 at 40 slices per phase: 51 instead of 89 iterations) and of longer ones
  /// (with the exact curvature, the benchmark's P3 at 20 slices per phase cycles with
  /// period 8 without it: 300 iterations, infeasible; 60 with it) and the stall stop
  /// (15 iterations within 1e-4 violation and 1e-4 relative cost change: with the
  /// Gauss-Newton Hessian Ipopt may cycle next to a feasible optimum), and the no-progress
  /// stop after 30 iterations without halving the violation (50 before session 9: 87 % of
  /// the P3 seconds of the puzzle runs went to infeasible P3s; with 30 the search runs
  /// about 1.5x the P3s in 60 s and finds more solutions, docs/pathopt.md "Session 9"), and
  /// the kept iterate's patience of 15 iterations (a solve that left its best feasible
  /// iterate ends with it 15 iterations later: in two puzzle runs, 37 feasible P3s spent a
  /// median of 50 further iterations without a better one; docs/pathopt.md "Session 15").
  optim::SolverOptions solver = defaultSolverOptions();

  static optim::SolverOptions defaultSolverOptions() {
    optim::SolverOptions s;
    s.adaptiveMu = true;
    s.cycleDamping = true;
    s.longCycleDamping = true;
    s.stallIterations = 15;
    s.stallRelativeDecrease = 1e-4;
    s.stallConstraintTolerance = 1e-4;
    s.progressIterations = 30;
    s.keptPatience = 15;
    return s;
  }
  /// Add the curvature of every nonlinear constraint (equalities, and inequalities with a
  /// non-negligible multiplier) to the Gauss-Newton Hessian of the costs, by forward
  /// differences of J^T lambda over the term's columns: Ipopt then takes Newton steps on
  /// the Lagrangian. Without it distances contribute only their analytic convex part and
  /// Ipopt, missing lambda * (second derivatives of the kinematics), tends to cycle next to
  /// a feasible point (measured in docs/pathopt.md).
  bool numericCurvature = true;
  /// With numericCurvature: take the exact second derivatives where the feature has them
  /// (kinematic features, distances with unique witness features, impulse and push normals
  /// at vertex-vertex or vertex-face contacts; see docs/pathopt.md) and the finite
  /// differences only elsewhere: 30-50 % less time per iteration, the same iterates to about
  /// 1e-5. false: finite differences everywhere. On by default since session 9: over the
  /// eight puzzles (two seeds, 60 s) 47 verified solutions against 36 with the differences;
  /// on the benchmark's P3 at 20 slices per phase it needs the long-cycle damping (on by
  /// default) to leave a cycle of period 8 (docs/pathopt.md, "Session 9").
  bool analyticCurvature = true;
  /// P1 and P2: when a solve ends infeasible, solve again from up to this many perturbed
  /// starts (robot joints moved by N(0, restartNoise^2) rad, clipped to their limits; one
  /// generator seeded from `seed`), time permitting. Local solvers stop at infeasible
  /// stationary points of the violation; another start often leaves them (the original
  /// added noise to every start).
  int restarts = 2;
  /// Which starts a P1 or P2 solve makes (the search's two passes over a P2, docs/lgp.md).
  /// kAll: the plain solve, then as needed the contact sides, the restarts and the other
  /// Hessian. kFirst: the plain solve and, for a P2 with a strike or push, the first contact
  /// side. kRest: everything after those, whose outcome the caller knows to be infeasible.
  /// A kFirst then a kRest solve of the same bound and seed make the same starts as one
  /// kAll solve, each with its own time limit.
  enum class Starts { kAll, kFirst, kRest };
  Starts starts = Starts::kAll;
  /// A kRest solve makes no further start once its starts have taken this many solver
  /// iterations (0 = no cap). 250 (session 19): in the puzzles every P2 that its other
  /// starts made feasible was found within 100 iterations of them (two pushes); the rest
  /// pass of a strike that stays infeasible ran all its sides to about 1000 iterations, a
  /// third of RSS'18 p6's P2 seconds.
  int restStartsIterations = 250;
  /// P2: when a solve of a skeleton with an impulse exchange or a push ends infeasible, try
  /// up to this many contact sides before the perturbed restarts: for the k-th horizontal
  /// direction d (starting from the one that points from the struck object towards the
  /// robot, then alternating around it), a first solve pulls the striker or pusher to the
  /// side of the object opposite d (and a push starts along d), and the bound's own program
  /// is solved from there. A local solver otherwise keeps the striker on whichever side it
  /// first meets the object (a hook that must reach behind a ball to pull it).
  int contactSides = 8;
  /// Contact sides of a push by a long pusher (half length over 15 cm, a stick): per side,
  /// first a guided solve with the pusher meeting the object end-on (PathProblem::
  /// contactSeed's `endOn`), then the side-on one. On: with the over-the-top seed and
  /// endOnPushCone, RSS'18 p3's push is P2-feasible with a real push (side 2) and, at 30
  /// slices per phase, P3-feasible and verified (docs/stick-puzzles.md); a push by a short
  /// pusher skips these sides.
  bool pushEndOnSides = true;
  /// pushNormalCone of the end-on sides' solves (guided and free; rad, in (0, pi/2]): their
  /// point is then a push with the normal within this cone of -d, also feasible for the
  /// bound's own cone when that is wider. pi/4 (measured on RSS'18 p2 and p3 in
  /// docs/stick-puzzles.md): with pi/2 the stick coming over the ball slides on top of it.
  double endOnPushCone = M_PI / 4;
  /// Iteration cap of the guided first solve of an end-on side (push-to-pad's needs about
  /// 400 to reach a feasible guided point).
  int endOnGuidedIterations = 400;
  /// Iteration cap of the guided first solve of each contact side.
  int guidedIterations = 60;
  /// Iteration cap of each P1 solve (a 2-slice program: feasible ones converge in 5-30
  /// iterations on the RSS'18 puzzles, and the search runs hundreds of them).
  int poseMaxIterations = 100;
  /// The full path's (P3's) own early stops, replacing the solver's for kPath solves:
  /// optim::SolverOptions::progressIterations (-1: the solver's) and violationSchedule.
  /// Since session 10: the no-progress stop at 50 and a schedule of 1 by iteration 20, 0.3
  /// by 40, 0.1 by 60. Traces of every P3 solver run of two puzzle benchmarks (all eight
  /// puzzles, 60 s, seeds 1 and 2, the stop at 50): the schedule cuts none of the 63 runs that
  /// ended feasible and 41 % of the iterations of the others; the stop at 30 (session 9)
  /// cut 8 feasible runs for 37 %. Over the puzzles: 56 verified solutions against 50
  /// (docs/pathopt.md, "Session 10").
  int pathProgressIterations = 50;
  std::vector<std::pair<int, double>> pathViolationSchedule = {{20, 1.0}, {40, 0.3}, {60, 0.1}};
  double restartNoise = 0.5;
  /// When a solve ends infeasible, solve once more from the same start with
  /// numericCurvature flipped (the two Hessians fail on different problems), time permitting.
  bool curvatureFallback = true;
  /// The same for P3 (the P3 solve again with the other Hessian, then P2 and P3 both again
  /// with it). Off: no feasible P3 of two puzzle benchmark runs came from it, and it cost
  /// every failing P3 a third to a half more (docs/pathopt.md).
  bool pathCurvatureFallback = false;
  /// P3 initialisation of a push: the pushed object moves along its line starting and
  /// ending at rest (smoothstep in time), and the robot joints keep the pusher's pose
  /// relative to it, interpolated between the push's two P2 keyframes (a small damped
  /// least-squares solve per slice), instead of the straight joint-space line between the
  /// keyframes (on which pusher and object separate).
  /// Off by default: measured on RSS'18 p1 and p2 it did not make P3 feasible where the
  /// straight line failed (docs/pathopt.md, "Pushes").
  bool pushContactInit = false;
  /// P3 initialisation of a throw: over the phase that holds the object before its release,
  /// the robot joints swing it from rest to its release point with the velocity its flight
  /// starts with (a cubic in time; damped least squares per slice), instead of releasing it
  /// from the still hand of the P2 keyframes.
  bool throwWindUp = true;
  /// P3 initialisation of a hit by a striker the robot holds (hit, hitSlide, hitSlideSit):
  /// over the phase before the exchange, the robot joints swing the striker from rest to
  /// its contact point, arriving at 2/3 of the struck object's velocity just after the
  /// exchange (a cubic in time; damped least squares per slice), instead of arriving on the
  /// joint-space line between P2's still keyframes, which approaches from any direction at
  /// no speed and violates the restitution bound by the struck object's whole velocity.
  bool hitWindUp = true;
  /// The wind-up moves the striker's frame origin along the cubic instead of its contact
  /// point (the contact point then swept by the line's turn). Neither start is the better one
  /// on every skeleton (docs/pathopt.md, session 14).
  bool hitWindUpAtOrigin = false;
  /// When P3 of a skeleton with a held striker's hit ends infeasible with its worst row at
  /// an exchange (impulse, restitution, touch), it is solved once more from the same P2
  /// point with the other wind-up (hitWindUpAtOrigin flipped), time permitting.
  bool hitWindUpRetry = true;
  /// P2: weight of the throw-swing cost (internal::ThrowSwing; 0 = off): the keyframe that
  /// releases a thrown object lies half the release velocity times the phase's duration
  /// beyond the keyframe that starts the phase, as for a swing from rest with constant
  /// acceleration. Without it P2 releases a throw from where the hand picked the object up
  /// (on the table) at the full flight velocity, which P3 then cannot reach. On since
  /// session 11: over the eight puzzles, two seeds, 58 verified solutions against 53 without
  /// (RSS'18 p2 solved, relay-throw's 12th solution at 18-19 s instead of 30; docs/pathopt.md).
  double throwSwingWeight = 1000;
  /// P3: after a feasible solve, collision pairs are chosen again near the solution (they
  /// were chosen near the initial guess); where one of the new pairs is violated, P3 is
  /// solved again from the solution with both sets of pairs and, if that fails, from the
  /// initial guess with them, at most this many times. The second start (session 12): the
  /// repair from a solution whose thrown ball is in the table often stalls, while the solve
  /// from the guess that knows the pair from its first iteration goes around it (over the
  /// eight puzzles, seed 1, 60 s: 30 verified solutions against 28 without; RSS'18 p4
  /// reaches 12; docs/pathopt.md, "Session 12").
  int collisionRechecks = 2;
  /// P3 coarse to fine: when > 0 (and below slicesPerPhase), P3 is first solved with this
  /// many slices per phase (at most coarsePathIterations Ipopt iterations, no fallbacks);
  /// when that is feasible, the full path starts from it instead of from P2. When either
  /// fails, the full path is solved from P2 as without it.
  int coarsePathSlices = 0;
  int coarsePathIterations = 150;
  /// Before P3: make the robot's motion between consecutive P2 keyframes collision-free
  /// with OMPL's RRTConnect in joint space (held objects attached, pathopt/ompl_init.hpp);
  /// P3 then starts from the shortcut and resampled paths instead of straight lines.
  bool omplInit = false;
  /// Seconds of RRTConnect per segment (a bound spends at most half its timeLimit on it).
  double omplTimeLimit = 1.0;
  /// Joint-space distance between collision checks along a planned motion (rad).
  double omplResolution = 0.02;
  /// Seed for randomised parts: the OMPL initialisation (deterministic for a fixed seed as
  /// long as RRTConnect finishes within omplTimeLimit). The solves themselves are
  /// deterministic.
  unsigned seed = 0;

  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

}  // namespace corvid::pathopt

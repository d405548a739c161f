#include "lgp/mbts.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <ostream>
#include <set>
#include <thread>

#include "lgp/bound_batch.hpp"
#include "lgp/goal_distance.hpp"
#include "lgp/symbolic_state.hpp"

namespace corvid::lgp {

const char* searchStatusName(SearchStatus s) {
  switch (s) {
    case SearchStatus::kSolutions: return "solutions";
    case SearchStatus::kTimeLimit: return "time-limit";
    case SearchStatus::kExhausted: return "exhausted";
    case SearchStatus::kNodeLimit: return "node-limit";
  }
  return "unknown";
}

std::vector<int> SearchResult::ranking() const {
  std::vector<int> r(solutions.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = static_cast<int>(i);
  std::stable_sort(r.begin(), r.end(),
                   [&](int a, int b) { return solutions[a].cost < solutions[b].cost; });
  return r;
}

std::string skeletonText(const pathopt::Skeleton& s) {
  std::string out;
  for (const auto& st : s.steps) {
    if (!out.empty()) out += ' ';
    out += "(" + st.action;
    for (const auto& a : st.args) out += " " + a;
    out += ")";
  }
  return out;
}

namespace {

enum class Mark { kUnknown, kFeasible, kInfeasible };

struct Node {
  int id = 0;
  int parent = -1;
  task::OperatorId op = -1;
  int depth = 0;
  SymbolicState state;
  std::vector<task::OperatorId> infeasible;  ///< sorted: actions known infeasible here
  std::vector<int> children;
  double symCost = 0;
  double toGo = 0;  ///< symbolic cost from here to the goal (GoalDistance; 0 when off)
  bool terminal = false;
  bool dead = false;
  Mark mark[3] = {Mark::kUnknown, Mark::kUnknown, Mark::kUnknown};
  double cost[3] = {0, 0, 0};
  /// Sum of the P1 costs along the path from the root: P1 costs only the node's own step,
  /// so only the sum compares nodes of different depths (a throw step costs ~0 at P1,
  /// a push ~5: ordered by own cost, throw subtrees starved every push for 100 s on p1).
  double p1Path = 0;
  std::shared_ptr<BoundOutcome> outcome[3];
};

using Queue = std::set<std::pair<double, int>>;

/// Serves its nodes alternately by cost and breadth first (symbolic cost, then age), as the
/// original search took half of its P1 solves by symbolic cost. P1 bounds of dynamic steps
/// (a throw, a flight, a strike by a flying tool) cost ~0, so cost order alone starves
/// every shallow alternative: on RSS'18 p1, throw-the-hook subtrees kept the three-step
/// push of the hook from P2 for the whole 100 s.
class AlternatingQueue {
 public:
  void insert(double cost, double breadthKey, int id) {
    erase(id);
    keys_[id] = {cost, breadthKey};
    byCost_.insert({cost, id});
    byBreadth_.insert({breadthKey, id});
  }
  bool empty() const { return keys_.empty(); }
  std::size_t size() const { return keys_.size(); }
  int pop() {
    const int id = (breadthTurn_ ? byBreadth_ : byCost_).begin()->second;
    breadthTurn_ = !breadthTurn_;
    erase(id);
    return id;
  }

 private:
  void erase(int id) {
    auto it = keys_.find(id);
    if (it == keys_.end()) return;
    byCost_.erase({it->second.first, id});
    byBreadth_.erase({it->second.second, id});
    keys_.erase(it);
  }
  std::map<int, std::pair<double, double>> keys_;
  Queue byCost_, byBreadth_;
  bool breadthTurn_ = false;
};


class Search {
 public:
  Search(const LgpTask& task, const BoundEvaluator& ev, const SearchOptions& opt,
         const SolutionCallback& cb)
      : task_(task), evaluator_(ev), opt_(opt), onSolution_(cb) {
    int n = opt.threads > 0 ? opt.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    threads_ = n;
    if (opt.p1Share > 0) ++n;
    for (int i = 0; i < n; ++i) workers_.push_back(evaluator_.makeWorker());
    buildFrameIndex();
    if (opt.goalDistance) {
      distance_ = std::make_unique<GoalDistance>(task_.symbolic, task_.stepCost, opt.maxDepth);
      result_.stats.symbolicStates = static_cast<long long>(distance_->numStates());
    }
  }

  SearchResult run() {
    start_ = std::chrono::steady_clock::now();
    startSteady_ = steadySeconds();
    cpuAtStart_ = processCpuSeconds();
    Node root;
    root.state = initialState(task_.symbolic);
    root.mark[0] = Mark::kFeasible;
    root.terminal = isGoal(task_.symbolic, root.state);
    root.toGo = toGo(root.state);
    nodes_.push_back(std::move(root));
    result_.stats.nodes = 1;
    if (!nodes_[0].terminal) expandQueue_.insert(0.0, 0.0, 0);

    BoundPool pool(workers_, opt_.processes);
    pool_ = &pool;
    for (;;) {
      if (elapsed() >= opt_.timeLimit) {
        result_.status = SearchStatus::kTimeLimit;
        break;
      }
      if (lane_.nodes.empty()) formLane();
      // Nothing runs and nothing is left to start: every outcome has arrived and merged.
      if (lane_.nodes.empty() && waiting_.empty() && retry_.empty() && pool.busy() == 0) {
        result_.status = result_.stats.nodes >= opt_.maxNodes ? SearchStatus::kNodeLimit
                                                              : SearchStatus::kExhausted;
        break;
      }
      // A free slot goes to the next terminal node's P2 (and P3) first, then to the other
      // starts of a P2 whose first starts failed, else to the lane. Chains take at most
      // `threads` slots; the lane what they leave, and at least the P1 slot.
      while (pool.busy() < pool.slots()) {
        const int chains = static_cast<int>(chains_.size());
        const bool chainSlot = chains < threads_;
        if (chainSlot && !waiting_.empty())
          startChain(pool, waiting_, opt_.twoPassP2 ? BoundEffort::kFirst : BoundEffort::kAll);
        else if (chainSlot && !retry_.empty())
          startChain(pool, retry_, BoundEffort::kRest);
        else if (lane_.next < lane_.nodes.size() &&
                 static_cast<int>(lane_.missing) < std::max(threads_ - chains, p1SlotOpen()))
          startLaneJob(pool);
        else
          break;
      }
      double timeout = std::max(0.0, opt_.timeLimit - elapsed());
      if (opt_.progress) timeout = std::min(timeout, opt_.progressInterval);
      for (auto& e : pool.wait(timeout)) receive(e);
      if (!lane_.nodes.empty() && lane_.missing == 0 && lane_.next == lane_.nodes.size())
        mergeLane();
      progress(false);
      if (static_cast<int>(result_.solutions.size()) >= opt_.solutions) {
        result_.status = SearchStatus::kSolutions;
        break;
      }
    }
    pool.stop();
    pool_ = nullptr;
    result_.stats.elapsed = elapsed();
    result_.stats.cpuSeconds = processCpuSeconds() - cpuAtStart_;
    progress(true);
    return std::move(result_);
  }

 private:
  /// The jobs that steer the search, P1 of fresh nodes: one batch at a time, formed from the
  /// state after the previous batch merged and merged in batch order. P2 and P3 outcomes
  /// never change that state (terminal nodes have no children), so the lane's sequence is
  /// the same whatever the timing.
  struct Lane {
    std::vector<int> nodes;
    std::vector<pathopt::Skeleton> skeletons;
    std::vector<BoundOutcome> outcomes;
    std::vector<double> started, finished;
    std::size_t next = 0;     ///< the next job to start
    std::size_t missing = 0;  ///< started jobs whose outcome has not arrived
  };
  /// A terminal node's P2 with its P3 chained in the same worker; chains start alternately
  /// cheapest (path P1 cost + symbolic cost) and oldest first (`waiting_`).
  struct Chain {
    int node = 0;
    pathopt::Skeleton skeleton;
    double started = 0;
    double p2Finished = 0;
    BoundEffort effort = BoundEffort::kAll;
  };

  /// Next P1 batch: expands every node waiting for it (expandAll) or the best ones until the
  /// batch is full, then takes the batch from the P1 queue. Leaves the lane empty when there
  /// is nothing to evaluate.
  void formLane() {
    lane_ = Lane{};
    while ((opt_.expandAll || static_cast<int>(liveCount(p1_)) < opt_.batchP1) &&
           !expandQueue_.empty() &&
           result_.stats.nodes < opt_.maxNodes) {
      int n = expandQueue_.pop();
      if (!nodes_[n].dead) expand(n);
    }
    lane_.nodes = take(p1_, opt_.batchP1, 0);
    for (int n : lane_.nodes) lane_.skeletons.push_back(skeletonOf(n));
    lane_.outcomes.assign(lane_.nodes.size(), BoundOutcome{});
    lane_.started.assign(lane_.nodes.size(), 0);
    lane_.finished.assign(lane_.nodes.size(), 0);
  }

  /// From the skeleton, not the node id: the same skeleton gets the same seeds whatever
  /// order the search reaches it in (skeletonSeed).
  std::uint64_t jobSeed(int node, int li) const {
    std::vector<task::OperatorId> ops;
    skeletonOf(node, &ops);
    return skeletonSeed(opt_.seed, ops, li);
  }

  void startLaneJob(BoundPool& pool) {
    const std::size_t i = lane_.next++;
    PoolTask t;
    t.skeleton = lane_.skeletons[i];
    t.level = pathopt::BoundLevel::kPose;
    t.seed = jobSeed(lane_.nodes[i], 0);
    t.timeLimit = opt_.levelTimeLimit[0];
    t.deadline = startSteady_ + opt_.timeLimit;
    const int ticket = nextTicket_++;
    laneIndex_[ticket] = i;
    lane_.started[i] = elapsed();
    ++lane_.missing;
    pool.start(ticket, std::move(t));
  }

  void startChain(BoundPool& pool, AlternatingQueue& queue, BoundEffort effort) {
    const int n = popFront(queue);
    PoolTask t;
    t.skeleton = skeletonOf(n);
    t.level = pathopt::BoundLevel::kSequence;
    t.seed = jobSeed(n, 1);
    t.timeLimit = opt_.levelTimeLimit[1];
    t.effort = effort;
    t.previous = nodes_[n].outcome[0];
    t.deadline = startSteady_ + opt_.timeLimit;
    t.chained = true;
    t.chainedLevel = pathopt::BoundLevel::kPath;
    t.chainedSeed = jobSeed(n, 2);
    t.chainedTimeLimit = opt_.levelTimeLimit[2];
    const int ticket = nextTicket_++;
    Chain c;
    c.node = n;
    c.effort = effort;
    c.skeleton = t.skeleton;
    c.started = elapsed();
    chains_.emplace(ticket, std::move(c));
    pool.start(ticket, std::move(t));
  }

  void receive(BoundPool::Event& e) {
    const double finished = e.arrival - startSteady_;
    // P2 and P3 outcomes change nothing the P1 lane depends on (terminal nodes have no
    // children), so they merge at once: a solution counts as soon as its P3 ends.
    auto chain = chains_.find(e.ticket);
    if (chain != chains_.end()) {
      if (static_cast<int>(result_.solutions.size()) >= opt_.solutions) return;
      Chain& c = chain->second;
      const bool p2 = e.stage == 0;
      if (!p2 && e.outcome.status == kNotStartedStatus) return;  // the search is ending
      if (p2) c.p2Finished = finished;
      if (p2 && c.effort == BoundEffort::kFirst && !e.outcome.feasible && e.outcome.moreStarts) {
        // The first pass: the node waits for its other starts, behind every first pass.
        BoundRecord r = boundRecord(c.node, c.skeleton, 2, e.outcome, elapsed());
        r.status += " (first pass; the other starts are queued)";
        r.started = c.started;
        r.finished = finished;
        addBoundRecord(result_, r);
        if (!nodes_[c.node].dead)
          retry_.insert(chainKey(nodes_[c.node]), static_cast<double>(chainSeq_++), c.node);
        chains_.erase(chain);
        return;
      }
      merge(c.node, p2 ? 1 : 2, c.skeleton, e.outcome, p2 ? c.started : c.p2Finished, finished);
      if (!p2 || !nodes_[c.node].outcome[1]) chains_.erase(chain);
      return;
    }
    auto it = laneIndex_.find(e.ticket);
    if (it == laneIndex_.end()) return;
    lane_.outcomes[it->second] = std::move(e.outcome);
    lane_.finished[it->second] = finished;
    --lane_.missing;
    laneIndex_.erase(it);
  }

  /// Merges the P1 batch in batch order; its terminal nodes that passed join the P2 queue.
  void mergeLane() {
    for (std::size_t i = 0; i < lane_.nodes.size(); ++i) {
      const int n = lane_.nodes[i];
      merge(n, 0, lane_.skeletons[i], lane_.outcomes[i], lane_.started[i], lane_.finished[i]);
      const Node& node = nodes_[n];
      if (node.terminal && node.mark[0] == Mark::kFeasible && !node.dead)
        waiting_.insert(chainKey(node), static_cast<double>(chainSeq_++), n);
    }
    lane_ = Lane{};
    laneIndex_.clear();
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  template <class Q>
  static std::size_t liveCount(const Q& q) { return q.size(); }

  static int popFront(Queue& q) {
    const int n = q.begin()->second;
    q.erase(q.begin());
    return n;
  }
  static int popFront(AlternatingQueue& q) { return q.pop(); }

  template <class Q>
  std::vector<int> take(Q& q, int count, int levelIndex) {
    std::vector<int> out;
    while (!q.empty() && static_cast<int>(out.size()) < count) {
      int n = popFront(q);
      if (nodes_[n].dead || nodes_[n].mark[levelIndex] != Mark::kUnknown) continue;
      out.push_back(n);
    }
    return out;
  }

  void buildFrameIndex() {
    std::map<std::string, int> index;
    related_.resize(task_.relatedFrames.size());
    for (std::size_t op = 0; op < task_.relatedFrames.size(); ++op) {
      for (const auto& f : task_.relatedFrames[op]) {
        auto it = index.emplace(f, static_cast<int>(index.size())).first;
        related_[op].push_back(it->second);
      }
      std::sort(related_[op].begin(), related_[op].end());
    }
  }

  bool touches(task::OperatorId a, task::OperatorId b) const {
    if (a < 0 || b < 0) return false;
    const auto& x = related_[a];
    const auto& y = related_[b];
    std::size_t i = 0, j = 0;
    while (i < x.size() && j < y.size()) {
      if (x[i] == y[j]) return true;
      if (x[i] < y[j]) ++i; else ++j;
    }
    return false;
  }

  static bool contains(const std::vector<task::OperatorId>& v, task::OperatorId op) {
    return std::binary_search(v.begin(), v.end(), op);
  }

  void expand(int n) {
    ++result_.stats.expanded;
    const task::GroundTask& g = task_.symbolic;
    for (task::OperatorId op = 0; op < g.numOperators(); ++op) {
      if (result_.stats.nodes >= opt_.maxNodes) break;
      const Node& parent = nodes_[n];
      if (!applicable(g, parent.state, op)) continue;
      if (contains(parent.infeasible, op)) {
        ++result_.stats.generalisedPruned;
        continue;
      }
      SymbolicState next = successor(g, parent.state, op);
      bool goal = isGoal(g, next);
      if (parent.depth + 1 >= opt_.maxDepth && !goal) continue;
      if (distance_ && parent.depth + 1 + distance_->steps(next) > opt_.maxDepth) {
        ++result_.stats.distancePruned;
        continue;
      }
      Node child;
      child.id = static_cast<int>(nodes_.size());
      child.parent = n;
      child.op = op;
      child.depth = parent.depth + 1;
      child.state = std::move(next);
      child.terminal = goal;
      child.symCost = parent.symCost + task_.stepCost[op];
      child.toGo = toGo(child.state);
      for (auto lit : parent.infeasible)
        if (!touches(op, lit)) child.infeasible.push_back(lit);
      double priority = parent.p1Path + child.symCost + child.toGo;
      nodes_[n].children.push_back(child.id);
      p1_.insert(priority, breadthKey(child), child.id);
      nodes_.push_back(std::move(child));
      ++result_.stats.nodes;
    }
  }

  pathopt::Skeleton skeletonOf(int n, std::vector<task::OperatorId>* ops = nullptr) const {
    std::vector<task::OperatorId> chain;
    for (int m = n; m > 0; m = nodes_[m].parent) chain.push_back(nodes_[m].op);
    std::reverse(chain.begin(), chain.end());
    pathopt::Skeleton s;
    for (auto op : chain) s.steps.push_back(task_.steps[op]);
    if (ops) *ops = chain;
    return s;
  }

  void merge(int n, int li, const pathopt::Skeleton& sk, BoundOutcome& o, double started,
             double finished) {
    BoundRecord r = boundRecord(n, sk, li + 1, o, elapsed());
    r.started = started;
    r.finished = finished;
    addBoundRecord(result_, r);

    Node& node = nodes_[n];
    if (node.dead) return;
    if (!o.feasible) {
      node.mark[li] = Mark::kInfeasible;
      kill(n);
      if (li == 0 && opt_.generalise) generalise(n);
      return;
    }
    node.mark[li] = Mark::kFeasible;
    node.cost[li] = o.cost;
    node.outcome[li] = std::make_shared<BoundOutcome>(std::move(o));
    if (li == 0) {
      node.p1Path = (node.parent >= 0 ? nodes_[node.parent].p1Path : 0.0) + node.cost[0];
      if (!node.terminal)
        expandQueue_.insert(node.p1Path + node.symCost + node.toGo, breadthKey(node), n);
    } else if (li == 2) {
      Solution s;
      s.node = n;
      s.time = r.time;
      s.cost = node.cost[2];
      s.symbolicCost = node.symCost;
      for (int k = 0; k < 3; ++k) s.boundCost[k] = node.cost[k];
      s.skeleton = skeletonOf(n, &s.operators);
      s.trajectory = node.outcome[2]->trajectory;
      // Including the bound processes still running: the CPU spent until this solution.
      s.cpuTime = processCpuSeconds() - cpuAtStart_ + (pool_ ? pool_->runningCpuSeconds() : 0);
      result_.solutions.push_back(std::move(s));
      if (onSolution_) onSolution_(result_, static_cast<int>(result_.solutions.size()) - 1);
    }
  }

  void kill(int n) {
    std::vector<int> stack{n};
    while (!stack.empty()) {
      int m = stack.back();
      stack.pop_back();
      nodes_[m].dead = true;
      for (int c : nodes_[m].children) stack.push_back(c);
    }
  }

  /// The original's INFEASIBLE literal: at the nearest ancestor whose action touched one of
  /// the failed action's frames (or the root), valid in its subtree until another action
  /// touches those frames; unevaluated nodes of the same action there are cut.
  void generalise(int failed) {
    const task::OperatorId lit = nodes_[failed].op;
    int anchor = nodes_[failed].parent;
    while (anchor > 0 && !touches(nodes_[anchor].op, lit)) anchor = nodes_[anchor].parent;
    if (anchor < 0) anchor = 0;
    std::vector<int> stack{anchor};
    while (!stack.empty()) {
      int m = stack.back();
      stack.pop_back();
      Node& node = nodes_[m];
      auto& inf = node.infeasible;
      if (!contains(inf, lit)) inf.insert(std::lower_bound(inf.begin(), inf.end(), lit), lit);
      for (int c : node.children) {
        Node& child = nodes_[c];
        if (child.op == lit) {
          if (!child.dead && child.mark[0] == Mark::kUnknown) {
            kill(c);
            ++result_.stats.generalisedPruned;
          }
          continue;
        }
        if (!touches(child.op, lit)) stack.push_back(c);
      }
    }
  }

  void progress(bool final) {
    if (!opt_.progress) return;
    double t = elapsed();
    if (!final && t - lastProgress_ < opt_.progressInterval) return;
    lastProgress_ = t;
    const auto& s = result_.stats;
    double best = 0;
    for (const auto& sol : result_.solutions)
      if (best == 0 || sol.cost < best) best = sol.cost;
    char line[400];
    std::snprintf(line, sizeof line,
                  "mbts %7.2fs | tree %lld nodes, %lld expanded | P1 %lld (%lld infeasible) "
                  "P2 %lld (%lld) P3 %lld (%lld) | solutions %zu",
                  t, s.nodes, s.expanded, s.bounds[0], s.infeasible[0], s.bounds[1],
                  s.infeasible[1], s.bounds[2], s.infeasible[2], result_.solutions.size());
    *opt_.progress << line;
    if (!result_.solutions.empty()) {
      std::snprintf(line, sizeof line, ", best %.4g", best);
      *opt_.progress << line;
    }
    *opt_.progress << "\n" << std::flush;
  }

  const LgpTask& task_;
  const BoundEvaluator& evaluator_;
  SearchOptions opt_;
  SolutionCallback onSolution_;
  std::vector<std::unique_ptr<BoundWorker>> workers_;
  std::vector<std::vector<int>> related_;
  std::vector<Node> nodes_;
  /// Breadth-first order: symbolic cost so far plus to go (ties go to the older node, the
  /// smaller id). Without the goal distance, plain breadth first.
  static double breadthKey(const Node& n) { return n.symCost + n.toGo + 1e-9 * n.toGo; }
  double toGo(const SymbolicState& s) const { return distance_ ? distance_->cost(s) : 0.0; }
  /// 1 when the lane may use the P1 slot: P1 solves have had less than p1Share of the
  /// bound seconds so far.
  int p1SlotOpen() const {
    if (opt_.p1Share <= 0) return 0;
    const double* b = result_.stats.boundSeconds;
    return b[0] <= opt_.p1Share * (b[0] + b[1] + b[2]) ? 1 : 0;
  }
  std::unique_ptr<GoalDistance> distance_;
  int threads_ = 1;

  AlternatingQueue expandQueue_, p1_;
  Lane lane_;
  std::map<int, std::size_t> laneIndex_;  ///< ticket -> lane job
  /// Terminal nodes waiting for P2 (first pass), and for the P2 starts after the first pass,
  /// served alternately cheapest first (as the original took P2 on the terminal node with
  /// the best P1) and oldest first (cheapest alone let every cheaper newcomer pass a node:
  /// p1's solution waited for 30 s behind them).
  AlternatingQueue waiting_, retry_;
  long long chainSeq_ = 0;
  static double chainKey(const Node& n) { return n.p1Path + n.symCost; }
  std::map<int, Chain> chains_;           ///< running chains by ticket
  int nextTicket_ = 0;
  SearchResult result_;
  std::chrono::steady_clock::time_point start_;
  BoundPool* pool_ = nullptr;  ///< during run()
  double startSteady_ = 0;
  double cpuAtStart_ = 0;
  double lastProgress_ = -1e9;
};

}  // namespace

SearchResult solveMbts(const LgpTask& task, const BoundEvaluator& evaluator,
                       const SearchOptions& options, const SolutionCallback& onSolution) {
  Search s(task, evaluator, options, onSolution);
  return s.run();
}

}  // namespace corvid::lgp

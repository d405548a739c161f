#pragma once
/// @file
/// Open lists of the best-first searches and the alternation between two of them.

#include <cstdint>
#include <deque>
#include <map>
#include <utility>

#include "planners/search/search_task.hpp"

namespace corvid::planners {

/// An open list ordered by (primary key, secondary key), FIFO among equal keys, as Fast
/// Downward's tie-breaking lists: one FIFO bucket per distinct key pair (there are few),
/// the buckets in an ordered map. Deterministic.
template <class Payload>
class OpenList {
 public:
  void push(Cost primary, Cost secondary, const Payload& p) {
    const Key k{primary, secondary};
    if (!last_ || lastKey_ != k) {
      last_ = &buckets_[k];
      lastKey_ = k;
    }
    last_->push_back(p);
    ++size_;
  }
  /// Precondition: !empty().
  Payload pop() {
    auto it = buckets_.begin();
    Payload p = it->second.front();
    it->second.pop_front();
    --size_;
    if (it->second.empty()) {
      if (last_ == &it->second) last_ = nullptr;
      buckets_.erase(it);
    }
    return p;
  }
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  /// Smallest primary key; precondition: !empty().
  Cost minPrimary() const { return buckets_.begin()->first.first; }

 private:
  using Key = std::pair<Cost, Cost>;
  std::map<Key, std::deque<Payload>> buckets_;
  std::deque<Payload>* last_ = nullptr;
  Key lastKey_{0, 0};
  size_t size_ = 0;
};

/// Picks which of two queues (regular, preferred) to pop next: the one with the lowest
/// priority counter; each pop raises it by one, a boost lowers the preferred one.
class Alternation {
 public:
  /// 0 = regular, 1 = preferred; `-1` when both are empty.
  int choose(bool regularEmpty, bool preferredEmpty) {
    if (regularEmpty && preferredEmpty) return -1;
    int q = regularEmpty ? 1 : preferredEmpty ? 0 : (priority_[1] < priority_[0] ? 1 : 0);
    ++priority_[q];
    return q;
  }
  void boostPreferred(int amount) { priority_[1] -= amount; }

 private:
  long long priority_[2] = {0, 0};
};

}  // namespace corvid::planners

#pragma once
/// @file
/// A binary-heap open list ordered by (primary key, secondary key, insertion order):
/// FIFO among equal keys, so searches are deterministic.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "planners/search/search_task.hpp"

namespace corvid::planners {

template <class Payload>
class OpenList {
 public:
  struct Entry {
    Cost primary, secondary;
    std::uint64_t seq;
    Payload payload;
  };
  void push(Cost primary, Cost secondary, const Payload& p) {
    heap_.push_back(Entry{primary, secondary, seq_++, p});
    std::push_heap(heap_.begin(), heap_.end(), later);
  }
  Entry pop() {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    Entry e = heap_.back();
    heap_.pop_back();
    return e;
  }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  size_t bytes() const { return heap_.capacity() * sizeof(Entry); }

 private:
  static bool later(const Entry& a, const Entry& b) {
    if (a.primary != b.primary) return a.primary > b.primary;
    if (a.secondary != b.secondary) return a.secondary > b.secondary;
    return a.seq > b.seq;
  }
  std::vector<Entry> heap_;
  std::uint64_t seq_ = 0;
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

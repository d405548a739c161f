#pragma once
/// @file
/// Stores every state a search has seen exactly once, packed contiguously
/// (numWords() words each), and maps a state to its dense id with an open-addressing hash
/// table that keeps each entry's 32-bit hash next to its id.

#include <cstdint>
#include <memory>
#include <vector>

#include "planners/search/search_task.hpp"

namespace corvid::planners {

class StateRegistry {
 public:
  explicit StateRegistry(int numWords);

  /// Returns the id of `s` and whether it was new (then it was copied in).
  std::pair<StateId, bool> insert(const Word* s);
  const Word* state(StateId id) const {
    return chunks_[size_t(id) >> kChunkBits].get() + (size_t(id) & kChunkMask) * numWords_;
  }
  int size() const { return size_; }
  int numWords() const { return numWords_; }
  /// Bytes held by the pool and the table.
  size_t bytes() const;

 private:
  std::uint32_t hash(const Word* s) const;
  void grow();

  // States live in fixed-size chunks: growing never copies them nor doubles the memory.
  static constexpr int kChunkBits = 14;
  static constexpr size_t kChunkMask = (size_t(1) << kChunkBits) - 1;
  int numWords_;
  int size_ = 0;
  std::vector<std::unique_ptr<Word[]>> chunks_;
  struct Slot {
    std::uint32_t hash;
    StateId id;  // -1 when empty
  };
  std::vector<Slot> table_;
  size_t mask_ = 0;
};

}  // namespace corvid::planners

#include "planners/search/state_registry.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace corvid::planners {

StateRegistry::StateRegistry(int numWords) : numWords_(numWords) {
  table_.assign(1024, Slot{0, -1});
  mask_ = table_.size() - 1;
}

std::uint32_t StateRegistry::hash(const Word* s) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < numWords_; ++i) {
    std::uint64_t k = s[i] * 0xbf58476d1ce4e5b9ull;
    k ^= k >> 31;
    h = (h ^ k) * 0x94d049bb133111ebull;
    h ^= h >> 29;
  }
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

void StateRegistry::grow() {
  std::vector<Slot> old;
  old.swap(table_);
  table_.assign(old.size() * 2, Slot{0, -1});
  mask_ = table_.size() - 1;
  for (const Slot& e : old) {
    if (e.id < 0) continue;
    size_t i = e.hash & mask_;
    while (table_[i].id >= 0) i = (i + 1) & mask_;
    table_[i] = e;
  }
}

std::pair<StateId, bool> StateRegistry::insert(const Word* s) {
  const std::uint32_t h = hash(s);
  size_t i = h & mask_;
  while (table_[i].id >= 0) {
    if (table_[i].hash == h) {
      const Word* other = state(table_[i].id);
      int w = 0;
      while (w < numWords_ && other[w] == s[w]) ++w;
      if (w == numWords_) return {table_[i].id, false};
    }
    i = (i + 1) & mask_;
  }
  if (size_ == std::numeric_limits<StateId>::max())
    throw std::length_error("state registry full");
  const StateId id = size_++;
  if ((size_t(id) & kChunkMask) == 0)
    chunks_.emplace_back(new Word[(kChunkMask + 1) * size_t(numWords_)]);
  Word* dst = chunks_.back().get() + (size_t(id) & kChunkMask) * numWords_;
  std::copy(s, s + numWords_, dst);
  table_[i] = Slot{h, id};
  if (size_t(size_) * 2 > table_.size()) grow();
  return {id, true};
}

size_t StateRegistry::bytes() const {
  return chunks_.size() * (kChunkMask + 1) * size_t(numWords_) * sizeof(Word) +
         table_.capacity() * sizeof(Slot);
}

}  // namespace corvid::planners

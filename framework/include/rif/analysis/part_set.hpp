#pragma once
/// @file PartSet: a set of part indices 0..n-1 as a bitset. Up to 64 parts it is one machine word
/// held inline (no allocation); beyond that it grows to as many words as needed.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace rif {

/// Number of 64-bit words for n bits.
constexpr std::size_t words_for(std::size_t n) { return (n + 63) / 64; }

/// A set of part indices. The universe size is fixed at construction; all binary operations
/// require equal universes.
class PartSet {
 public:
  using Word = std::uint64_t;

  PartSet() = default;
  /// The empty set over parts 0..n-1.
  explicit PartSet(std::size_t n) : n_(n), wide_(n > 64 ? words_for(n) : 0, 0) {}
  /// {i...} over parts 0..n-1.
  PartSet(std::size_t n, std::initializer_list<std::size_t> members) : PartSet(n) {
    for (std::size_t i : members) insert(i);
  }
  /// All of 0..n-1.
  static PartSet full(std::size_t n);

  std::size_t universe() const { return n_; }
  std::size_t word_count() const { return n_ > 64 ? wide_.size() : 1; }
  Word* words() { return n_ > 64 ? wide_.data() : &small_; }
  const Word* words() const { return n_ > 64 ? wide_.data() : &small_; }

  bool contains(std::size_t i) const { return (words()[i >> 6] >> (i & 63)) & 1U; }
  void insert(std::size_t i) { words()[i >> 6] |= Word{1} << (i & 63); }
  void erase(std::size_t i) { words()[i >> 6] &= ~(Word{1} << (i & 63)); }
  std::size_t count() const;
  bool empty() const;
  /// The smallest member, or universe() when empty.
  std::size_t first() const;
  /// The smallest member greater than i, or universe() when none.
  std::size_t next(std::size_t i) const;
  /// Members in increasing order.
  std::vector<std::size_t> members() const;

  bool is_subset_of(const PartSet& other) const;
  bool intersects(const PartSet& other) const;
  PartSet& operator|=(const PartSet& o);
  PartSet& operator&=(const PartSet& o);
  /// Set difference.
  PartSet& operator-=(const PartSet& o);
  PartSet operator|(const PartSet& o) const { PartSet r = *this; r |= o; return r; }
  PartSet operator&(const PartSet& o) const { PartSet r = *this; r &= o; return r; }
  PartSet operator-(const PartSet& o) const { PartSet r = *this; r -= o; return r; }
  /// Complement within the universe.
  PartSet complement() const;
  bool operator==(const PartSet& o) const;
  /// Lexicographic on members, so sets can be sorted deterministically.
  bool operator<(const PartSet& o) const;

 private:
  std::size_t n_ = 0;
  Word small_ = 0;
  std::vector<Word> wide_;
};

}  // namespace rif

#include "rif/analysis/part_set.hpp"

#include <algorithm>
#include <stdexcept>

namespace rif {

PartSet PartSet::full(std::size_t n) {
  PartSet s(n);
  Word* w = s.words();
  const std::size_t wc = s.word_count();
  for (std::size_t i = 0; i < wc; ++i) w[i] = ~Word{0};
  if (n % 64 != 0) w[wc - 1] = (Word{1} << (n % 64)) - 1;
  if (n == 0) w[0] = 0;
  return s;
}

std::size_t PartSet::count() const {
  std::size_t c = 0;
  const Word* w = words();
  for (std::size_t i = 0; i < word_count(); ++i) c += static_cast<std::size_t>(std::popcount(w[i]));
  return c;
}

bool PartSet::empty() const {
  const Word* w = words();
  for (std::size_t i = 0; i < word_count(); ++i) {
    if (w[i] != 0) return false;
  }
  return true;
}

std::size_t PartSet::first() const { return n_ == 0 ? 0 : (contains(0) ? 0 : next(0)); }

std::size_t PartSet::next(std::size_t i) const {
  ++i;
  if (i >= n_) return n_;
  const Word* w = words();
  std::size_t wi = i >> 6;
  Word cur = w[wi] & (~Word{0} << (i & 63));
  while (true) {
    if (cur != 0) return std::min(n_, wi * 64 + static_cast<std::size_t>(std::countr_zero(cur)));
    if (++wi >= word_count()) return n_;
    cur = w[wi];
  }
}

std::vector<std::size_t> PartSet::members() const {
  std::vector<std::size_t> out;
  for (std::size_t i = first(); i < n_; i = next(i)) out.push_back(i);
  return out;
}

bool PartSet::is_subset_of(const PartSet& o) const {
  const Word* a = words();
  const Word* b = o.words();
  for (std::size_t i = 0; i < word_count(); ++i) {
    if (a[i] & ~b[i]) return false;
  }
  return true;
}

bool PartSet::intersects(const PartSet& o) const {
  const Word* a = words();
  const Word* b = o.words();
  for (std::size_t i = 0; i < word_count(); ++i) {
    if (a[i] & b[i]) return true;
  }
  return false;
}

PartSet& PartSet::operator|=(const PartSet& o) {
  Word* a = words();
  const Word* b = o.words();
  for (std::size_t i = 0; i < word_count(); ++i) a[i] |= b[i];
  return *this;
}

PartSet& PartSet::operator&=(const PartSet& o) {
  Word* a = words();
  const Word* b = o.words();
  for (std::size_t i = 0; i < word_count(); ++i) a[i] &= b[i];
  return *this;
}

PartSet& PartSet::operator-=(const PartSet& o) {
  Word* a = words();
  const Word* b = o.words();
  for (std::size_t i = 0; i < word_count(); ++i) a[i] &= ~b[i];
  return *this;
}

PartSet PartSet::complement() const { return full(n_) - *this; }

bool PartSet::operator==(const PartSet& o) const {
  if (n_ != o.n_) return false;
  return std::equal(words(), words() + word_count(), o.words());
}

bool PartSet::operator<(const PartSet& o) const {
  const auto a = members();
  const auto b = o.members();
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace rif

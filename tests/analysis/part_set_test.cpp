#include <gtest/gtest.h>

#include <random>
#include <set>

#include "rif/analysis/part_set.hpp"

namespace rif {
namespace {

class PartSetSizes : public ::testing::TestWithParam<std::size_t> {};

TEST_P(PartSetSizes, BehavesLikeStdSet) {
  const std::size_t n = GetParam();
  std::mt19937 rng(static_cast<unsigned>(n));
  for (int round = 0; round < 50; ++round) {
    PartSet a(n), b(n);
    std::set<std::size_t> sa, sb;
    for (std::size_t i = 0; i < n; ++i) {
      if (rng() % 3 == 0) { a.insert(i); sa.insert(i); }
      if (rng() % 2 == 0) { b.insert(i); sb.insert(i); }
    }
    EXPECT_EQ(a.count(), sa.size());
    EXPECT_EQ(a.members(), std::vector<std::size_t>(sa.begin(), sa.end()));
    std::set<std::size_t> u = sa, in, diff;
    u.insert(sb.begin(), sb.end());
    for (auto x : sa) (sb.count(x) ? in : diff).insert(x);
    EXPECT_EQ((a | b).members(), std::vector<std::size_t>(u.begin(), u.end()));
    EXPECT_EQ((a & b).members(), std::vector<std::size_t>(in.begin(), in.end()));
    EXPECT_EQ((a - b).members(), std::vector<std::size_t>(diff.begin(), diff.end()));
    EXPECT_EQ(a.complement().count(), n - sa.size());
    EXPECT_EQ((a & b).is_subset_of(a), true);
    EXPECT_EQ(a.intersects(b), !in.empty());
    EXPECT_EQ(a.empty(), sa.empty());
    EXPECT_EQ(a.first(), sa.empty() ? n : *sa.begin());
  }
  EXPECT_EQ(PartSet::full(n).count(), n);
}

INSTANTIATE_TEST_SUITE_P(Widths, PartSetSizes, ::testing::Values(1, 7, 63, 64, 65, 128, 129, 1000));

}  // namespace
}  // namespace rif

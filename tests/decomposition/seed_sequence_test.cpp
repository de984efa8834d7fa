// engine::SeedSequence (the seed sequence of the decomposer's random source) against
// std::seed_seq: the same words must generate the same values for every output length (the
// standard's algorithm changes its parameters with the length), and so seed std::mt19937_64
// into the same stream, since every run's draws, hence every shipped result, depend on it.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "plugins/decomposers/bipartite/engine.hpp"

namespace rif {
namespace {

using plugins::decomposers::engine::SeedSequence;

const std::vector<std::array<std::uint32_t, 4>>& word_sets() {
  static const std::vector<std::array<std::uint32_t, 4>> sets{
      {0u, 0u, 0u, 0u},
      {1u, 0u, 0u, 0u},
      {0x8b8b8b8bu, 0x8b8b8b8bu, 0x8b8b8b8bu, 0x8b8b8b8bu},
      {0xffffffffu, 0xffffffffu, 31u, 0u},
      {0x9e3779b9u, 0x7f4a7c15u, 17u, 0u},
      {123456789u, 987654321u, 0xdeadbeefu, 0xcafef00du},
  };
  return sets;
}

TEST(SeedSequence, GeneratesWhatStdSeedSeqGenerates) {
  for (const auto& words : word_sets()) {
    for (std::size_t n : {0u, 1u, 2u, 3u, 4u, 5u, 6u, 7u, 38u, 39u, 67u, 68u, 622u, 623u, 624u, 1000u}) {
      std::seed_seq reference(words.begin(), words.end());
      std::vector<std::uint32_t> want(n);
      reference.generate(want.begin(), want.end());
      std::vector<std::uint32_t> got(n);
      SeedSequence(words).generate(got.begin(), got.end());
      EXPECT_EQ(got, want) << "words " << words[0] << " " << words[1] << " " << words[2] << " " << words[3]
                           << ", " << n << " values";
    }
  }
}

TEST(SeedSequence, SeedsMt19937_64AsStdSeedSeqDoes) {
  for (const auto& words : word_sets()) {
    std::seed_seq reference(words.begin(), words.end());
    std::mt19937_64 want(reference);
    SeedSequence seq(words);
    std::mt19937_64 got;
    got.seed(seq);
    for (int draw = 0; draw < 1000; ++draw) ASSERT_EQ(got(), want()) << "draw " << draw;
  }
}

TEST(SeedSequence, KeepsItsWords) {
  const std::array<std::uint32_t, 4> words{5u, 6u, 7u, 8u};
  const SeedSequence seq(words);
  EXPECT_EQ(seq.size(), 4u);
  std::array<std::uint32_t, 4> out{};
  seq.param(out.begin());
  EXPECT_EQ(out, words);
}

}  // namespace
}  // namespace rif

// The chain layout of a sweep, and how many chains a run on K ranks cuts it into.
#include <gtest/gtest.h>

#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"

using namespace vekta::instrument;

namespace {
/// Two G_s ramps of three stresses each.
ProtocolConfig two_ramps(int chains) {
  return parse_protocol(
      "[cell]\nG_s_uN_per_m = [2.43, 5.0]\n[sweep]\nshear_stress_Pa = [1.0, 2.0, 3.0]\nchains = " +
          std::to_string(chains) + "\n",
      "chains.toml");
}
}  // namespace

TEST(ProtocolChains, RampsAreCutIntoContiguousPiecesInAscendingStress) {
  const ProtocolConfig p = two_ramps(2);
  const std::vector<std::vector<size_t>> order = chain_layout(expand_cases(p), 2);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0], (std::vector<size_t>{0, 1}));  // 2.43 uN/m: 1 and 2 Pa, then 3 Pa
  EXPECT_EQ(order[1], (std::vector<size_t>{2}));
  EXPECT_EQ(order[2], (std::vector<size_t>{3, 4}));
  EXPECT_EQ(order[3], (std::vector<size_t>{5}));
}

TEST(ProtocolChains, MoreRanksThanChainsTakeTheFewestChainsThatGiveEachRankOne) {
  const ProtocolConfig p = two_ramps(1);
  const std::vector<Case> cases = expand_cases(p);
  EXPECT_EQ(chains_for_ranks(p, cases, 1), 1);
  EXPECT_EQ(chains_for_ranks(p, cases, 2), 1);  // two ramps: a chain each already
  EXPECT_EQ(chains_for_ranks(p, cases, 3), 2);  // four chains
  EXPECT_EQ(chains_for_ranks(p, cases, 4), 2);
  EXPECT_EQ(chains_for_ranks(p, cases, 5), 3);  // every case its own chain
  EXPECT_EQ(chains_for_ranks(p, cases, 64), 3);
  EXPECT_EQ(chains_for_ranks(two_ramps(3), cases, 2), 3);  // never fewer than the protocol's
}

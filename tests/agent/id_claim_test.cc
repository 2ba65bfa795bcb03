// The rules of the id-claim protocol (IdClaimBook), without DDS.
#include "umbra/agent/id_claim.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace umbra::agent {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr double kSettle_s = 2.0;
constexpr std::int64_t kSettle_ns = 2'000'000'000;
constexpr std::int64_t kT0_ns = 1'700'000'000'000'000'000;

std::vector<RobotId> Ids(std::initializer_list<int> values) {
  std::vector<RobotId> out;
  for (int v : values) out.push_back(RobotId(v));
  return out;
}

TEST(ClaimBeats, SmallerClaimantWinsWithinTheWindow) {
  const ClaimRecord a{RobotId(3), "01.0f.aa", kT0_ns + 500'000'000};
  const ClaimRecord b{RobotId(3), "01.0f.bb", kT0_ns};
  EXPECT_TRUE(ClaimBeats(a, b, kSettle_ns));
  EXPECT_FALSE(ClaimBeats(b, a, kSettle_ns));
}

TEST(ClaimBeats, ClaimSettledBeforeTheOtherWinsWhateverItsClaimant) {
  const ClaimRecord settled{RobotId(3), "01.0f.ff", kT0_ns};
  const ClaimRecord late{RobotId(3), "01.0f.00", kT0_ns + kSettle_ns + 1};
  EXPECT_TRUE(ClaimBeats(settled, late, kSettle_ns));
  EXPECT_FALSE(ClaimBeats(late, settled, kSettle_ns));
}

TEST(ClaimBeats, IsAntisymmetricForDistinctClaimants) {
  std::mt19937 random(7);
  std::uniform_int_distribution<std::int64_t> offset(-3 * kSettle_ns, 3 * kSettle_ns);
  for (int i = 0; i < 1000; ++i) {
    const ClaimRecord a{RobotId(1), "a" + std::to_string(random() % 50), kT0_ns + offset(random)};
    const ClaimRecord b{RobotId(1), "a" + std::to_string(random() % 50), kT0_ns + offset(random)};
    if (a.claimant == b.claimant) {
      EXPECT_FALSE(ClaimBeats(a, b, kSettle_ns));
      EXPECT_FALSE(ClaimBeats(b, a, kSettle_ns));
    } else {
      EXPECT_NE(ClaimBeats(a, b, kSettle_ns), ClaimBeats(b, a, kSettle_ns))
          << a.claimant << " " << b.claimant;
    }
  }
}

TEST(IdClaimBook, RejectsAnEmptySelfAndABadWindow) {
  EXPECT_THROW(IdClaimBook("", kSettle_s), std::invalid_argument);
  try {
    IdClaimBook book("me", 0.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("settle window"));
  }
}

TEST(IdClaimBook, EveryRobotIsFreeInAnEmptyBook) {
  const IdClaimBook book("me", kSettle_s);
  EXPECT_THAT(book.FreeIds(Ids({4, 1, 2, 4})), ElementsAre(RobotId(1), RobotId(2), RobotId(4)));
}

TEST(IdClaimBook, ClaimsAndStatesOfOthersTakeIds) {
  IdClaimBook book("me", kSettle_s);
  EXPECT_TRUE(book.RecordClaim("w1", {RobotId(2), "other", kT0_ns}));
  EXPECT_TRUE(book.RecordState("s1", RobotId(3)));
  EXPECT_THAT(book.FreeIds(Ids({1, 2, 3, 4})), ElementsAre(RobotId(1), RobotId(4)));
}

TEST(IdClaimBook, OwnClaimsAreIgnored) {
  IdClaimBook book("me", kSettle_s);
  EXPECT_FALSE(book.RecordClaim("w-own", {RobotId(2), "me", kT0_ns}));
  EXPECT_THAT(book.FreeIds(Ids({1, 2})), ElementsAre(RobotId(1), RobotId(2)));
  EXPECT_EQ(book.FindRival({RobotId(2), "me", kT0_ns}), std::nullopt);
}

TEST(IdClaimBook, NewerClaimOfAClaimantReplacesItsOlderOne) {
  IdClaimBook book("me", kSettle_s);
  book.RecordClaim("w1", {RobotId(2), "other", kT0_ns});
  EXPECT_TRUE(book.RecordClaim("w1", {RobotId(5), "other", kT0_ns + 10}));
  // A stale sample (delivered late) does not bring the old claim back.
  EXPECT_FALSE(book.RecordClaim("w1", {RobotId(2), "other", kT0_ns}));
  EXPECT_FALSE(book.RecordClaim("w1", {RobotId(5), "other", kT0_ns + 10}));
  EXPECT_THAT(book.FreeIds(Ids({2, 5})), ElementsAre(RobotId(2)));
  EXPECT_EQ(book.claim_count(), 1u);
}

TEST(IdClaimBook, ClaimsOfALostWriterAreFreeAgain) {
  IdClaimBook book("me", kSettle_s);
  book.RecordClaim("w1", {RobotId(1), "a", kT0_ns});
  book.RecordClaim("w2", {RobotId(2), "b", kT0_ns});
  book.RecordState("s3", RobotId(3));
  EXPECT_TRUE(book.ForgetWriter("w1"));
  EXPECT_TRUE(book.ForgetWriter("s3"));
  EXPECT_FALSE(book.ForgetWriter("unknown"));
  EXPECT_THAT(book.FreeIds(Ids({1, 2, 3})), ElementsAre(RobotId(1), RobotId(3)));
}

TEST(IdClaimBook, ClaimHandedToAnotherWriterSurvivesTheFirstWritersLoss) {
  IdClaimBook book("me", kSettle_s);
  const ClaimRecord claim{RobotId(3), "claimer", kT0_ns};
  book.RecordClaim("claimer-writer", claim);
  // The agent's participant republishes the same claim, then the claimer's goes.
  EXPECT_TRUE(book.RecordClaim("agent-writer", claim));
  EXPECT_FALSE(book.ForgetWriter("claimer-writer"));
  EXPECT_THAT(book.FreeIds(Ids({3})), IsEmpty());
  EXPECT_TRUE(book.ForgetWriter("agent-writer"));
  EXPECT_THAT(book.FreeIds(Ids({3})), ElementsAre(RobotId(3)));
}

TEST(IdClaimBook, NoIdIsFreeWhenEveryRobotIsClaimed) {
  IdClaimBook book("me", kSettle_s);
  book.RecordClaim("w1", {RobotId(1), "a", kT0_ns});
  book.RecordClaim("w2", {RobotId(2), "b", kT0_ns});
  EXPECT_THAT(book.FreeIds(Ids({1, 2})), IsEmpty());
}

TEST(IdClaimBook, ConcurrentClaimWithSmallerClaimantIsARival) {
  IdClaimBook book("01.0f.bb", kSettle_s);
  const ClaimRecord own{RobotId(4), "01.0f.bb", kT0_ns};
  book.RecordClaim("w-larger", {RobotId(4), "01.0f.cc", kT0_ns - 100});
  EXPECT_EQ(book.FindRival(own), std::nullopt);
  book.RecordClaim("w-smaller", {RobotId(4), "01.0f.aa", kT0_ns + 100});
  const auto rival = book.FindRival(own);
  ASSERT_TRUE(rival.has_value());
  EXPECT_THAT(*rival, HasSubstr("claimed by 01.0f.aa"));
}

TEST(IdClaimBook, ClaimsOnOtherIdsAreNoRivals) {
  IdClaimBook book("01.0f.bb", kSettle_s);
  book.RecordClaim("w", {RobotId(5), "01.0f.aa", kT0_ns});
  EXPECT_EQ(book.FindRival({RobotId(4), "01.0f.bb", kT0_ns}), std::nullopt);
}

TEST(IdClaimBook, SettledClaimBeatsALaterSmallerClaimant) {
  IdClaimBook book("01.0f.00", kSettle_s);
  book.RecordClaim("w", {RobotId(4), "01.0f.ff", kT0_ns});
  EXPECT_TRUE(book.FindRival({RobotId(4), "01.0f.00", kT0_ns + 10 * kSettle_ns}).has_value());
}

TEST(IdClaimBook, RunningAgentBeatsAnyClaim) {
  IdClaimBook book("01.0f.00", kSettle_s);
  book.RecordState("state-writer", RobotId(4));
  const auto rival = book.FindRival({RobotId(4), "01.0f.00", kT0_ns});
  ASSERT_TRUE(rival.has_value());
  EXPECT_THAT(*rival, HasSubstr("already runs as robot 4"));
}

// Many claimers that all see each other's claims: after each round the
// beaten ones pick again among the ids they see free. No id ends up with two
// winners and, with as many ids as claimers, every claimer wins one.
TEST(IdClaimBook, SimultaneousClaimersEndWithDistinctIds) {
  constexpr int kClaimers = 10;
  const std::vector<RobotId> robots = Ids({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  std::mt19937_64 random(42);
  std::vector<std::string> names;
  for (int i = 0; i < kClaimers; ++i) names.push_back("01.0f." + std::to_string(random() % 100000));
  std::map<std::string, ClaimRecord> current;  // the latest claim of each claimer
  std::set<std::string> won;
  for (int round = 0; round < 50 && won.size() < kClaimers; ++round) {
    std::map<std::string, ClaimRecord> next = current;
    for (const std::string& name : names) {
      if (won.count(name)) continue;
      IdClaimBook book(name, kSettle_s);
      for (const auto& [other, claim] : current) book.RecordClaim("w-" + other, claim);
      if (current.count(name) && !book.FindRival(current.at(name))) continue;  // still winning
      const std::vector<RobotId> free = book.FreeIds(robots);
      ASSERT_FALSE(free.empty()) << "round " << round;
      next[name] = {free[random() % free.size()], name, kT0_ns + round};
    }
    current = next;
    // A claim settles when, with every claim seen, nobody beats it.
    for (const std::string& name : names) {
      IdClaimBook book(name, kSettle_s);
      for (const auto& [other, claim] : current) book.RecordClaim("w-" + other, claim);
      if (!book.FindRival(current.at(name))) won.insert(name);
    }
  }
  ASSERT_EQ(won.size(), static_cast<std::size_t>(kClaimers));
  std::set<RobotId> ids;
  for (const auto& [name, claim] : current) ids.insert(claim.id);
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kClaimers));
}

}  // namespace
}  // namespace umbra::agent

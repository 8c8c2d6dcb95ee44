// Observation::allowed_turn (TurnLimits) is worked out on first ask; Chain::AllowedTurn gives
// the same bits whenever in a place it is first asked, which is what keeps traces unchanged.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <stdexcept>

#include "centibug/planner.h"
#include "centibug/random.h"
#include "centibug/robot.h"

namespace centibug {
namespace {

TEST(TurnLimits, KnownValuesAndNoTurnByDefault) {
  const TurnLimits none;
  EXPECT_EQ(none.ccw(), 0.0);
  EXPECT_EQ(none.cw(), 0.0);
  const TurnLimits known(0.5, 0.25);
  EXPECT_EQ(known.ccw(), 0.5);
  EXPECT_EQ(known.cw(), 0.25);
  EXPECT_EQ(known.Toward(0.1), 0.5);
  EXPECT_EQ(known.Toward(0.0), 0.5);
  EXPECT_EQ(known.Toward(-0.1), 0.25);
}

TEST(TurnLimits, WorkedOutOnceOnFirstAskAndSharedByCopies) {
  int calls_ccw = 0;
  int calls_cw = 0;
  const TurnLimits limits([&](int sign) {
    (sign > 0 ? calls_ccw : calls_cw) += 1;
    return sign > 0 ? 0.75 : 0.125;
  });
  EXPECT_EQ(calls_ccw + calls_cw, 0);
  const TurnLimits copy = limits;  // NOLINT(performance-unnecessary-copy-initialization)
  EXPECT_EQ(copy.ccw(), 0.75);
  EXPECT_EQ(limits.ccw(), 0.75);
  EXPECT_EQ(calls_ccw, 1);
  EXPECT_EQ(calls_cw, 0);
  EXPECT_EQ(limits.Toward(-1.0), 0.125);
  EXPECT_EQ(copy.cw(), 0.125);
  EXPECT_EQ(calls_cw, 1);
}

TEST(TurnLimits, AfterExpiryAnAnsweredValueStaysAndAnUnaskedOneThrows) {
  TurnLimits limits([](int sign) { return sign > 0 ? 1.0 : 2.0; });
  const TurnLimits kept = limits;
  EXPECT_EQ(limits.ccw(), 1.0);
  limits.Expire();
  EXPECT_EQ(kept.ccw(), 1.0);
  EXPECT_THROW((void)kept.cw(), std::logic_error);
  EXPECT_THROW((void)limits.cw(), std::logic_error);
}

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Two identical chains with a joint limit that bites (0.6 rad) for the twin tests below.
struct TwinChains {
  ChainDef def = [] {
    ChainDef d;
    d.rakes = 6;
    d.max_joint_angle = 0.6;
    return d;
  }();
  Chain a{def, {{0.0, 0.0}, 0.0}};
  Chain b{def, {{0.0, 0.0}, 0.0}};
  /// With probability 0.4 drives both by the same random distance; says whether it did.
  bool MaybeDriveBoth(Rng& rng) {
    if (rng.Uniform() >= 0.4) return false;
    const double distance = rng.Uniform(0.005, 0.05);
    a.Forward(distance);
    b.Forward(distance);
    return true;
  }
};

// Two chains take the same random drives and turns; one asks AllowedTurn both ways after
// every move (as the simulator did before asking lazily), the other first asks only after
// the turns in place that follow. Their answers must agree to the bit, and so their turns.
TEST(TurnLimits, ChainRoomHasTheSameBitsWhenFirstAskedAfterTurnsInPlace) {
  TwinChains twins;
  Chain& eager = twins.a;
  Chain& lazy = twins.b;
  Rng rng(19);
  int turns_cut = 0;
  for (int move = 0; move < 400; ++move) {
    if (twins.MaybeDriveBoth(rng)) {
      (void)eager.AllowedTurn(+1);
      (void)eager.AllowedTurn(-1);
      continue;
    }
    const double want = rng.Uniform(-0.5, 0.5);
    const double made_eager = eager.Turn(want);
    const double made_lazy = lazy.Turn(want);
    ASSERT_EQ(Bits(made_eager), Bits(made_lazy)) << "move " << move;
    if (made_eager != want) ++turns_cut;
    ASSERT_EQ(Bits(eager.AllowedTurn(+1)), Bits(lazy.AllowedTurn(+1))) << "move " << move;
    ASSERT_EQ(Bits(eager.AllowedTurn(-1)), Bits(lazy.AllowedTurn(-1))) << "move " << move;
  }
  // The joint limit must have bitten, or the test showed nothing.
  EXPECT_GT(turns_cut, 20);
}

// A chain asked only through AllowedTurnPasses (a search carried part way) answers every
// test as the whole limit would, and turns by the same bits as one whose searches all ran to
// the end.
TEST(TurnLimits, PassesAnswersAsTheWholeLimitWould) {
  TwinChains twins;
  Chain& whole = twins.a;
  Chain& partial = twins.b;
  Rng rng(23);
  int passed = 0;
  int failed = 0;
  for (int move = 0; move < 400; ++move) {
    if (twins.MaybeDriveBoth(rng)) continue;
    for (int ask = 0; ask < 3; ++ask) {
      const int sign = rng.Uniform() < 0.5 ? 1 : -1;
      const double value = rng.Uniform(0.0, 0.7);
      const bool expected = whole.AllowedTurn(sign) >= value;
      ASSERT_EQ(partial.AllowedTurnPasses(sign, [value](double room) { return room >= value; }),
                expected)
          << "move " << move;
      (expected ? passed : failed) += 1;
    }
    const double want = rng.Uniform(-0.5, 0.5);
    (void)whole.AllowedTurn(want > 0.0 ? 1 : -1);  // its search run to the end
    ASSERT_EQ(Bits(whole.Turn(want)), Bits(partial.Turn(want))) << "move " << move;
  }
  EXPECT_GT(passed, 100);
  EXPECT_GT(failed, 100);
  EXPECT_EQ(Bits(whole.AllowedTurn(+1)), Bits(partial.AllowedTurn(+1)));
  EXPECT_EQ(Bits(whole.AllowedTurn(-1)), Bits(partial.AllowedTurn(-1)));
}

TEST(TurnLimits, PassesUsesTheKnownValueOrTheSourcesTest) {
  const TurnLimits known(0.5, 0.25);
  EXPECT_TRUE(known.Passes(0.1, [](double limit) { return limit >= 0.5; }));
  EXPECT_FALSE(known.Passes(-0.1, [](double limit) { return limit >= 0.5; }));
  int computed = 0;
  int tested = 0;
  const TurnLimits lazy([&](int) { return ++computed, 1.0; },
                        [&](int, const TurnLimits::Test& test) { return ++tested, test(1.0); });
  EXPECT_TRUE(lazy.Passes(0.2, [](double limit) { return limit > 0.9; }));
  EXPECT_EQ(computed, 0);
  EXPECT_EQ(tested, 1);
  EXPECT_EQ(lazy.ccw(), 1.0);  // once known, the value answers
  EXPECT_TRUE(lazy.Passes(0.2, [](double limit) { return limit > 0.9; }));
  EXPECT_EQ(tested, 1);
}

}  // namespace
}  // namespace centibug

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

// Two chains take the same random drives and turns; one asks AllowedTurn both ways after
// every move (as the simulator did before asking lazily), the other first asks only after
// the turns in place that follow. Their answers must agree to the bit, and so their turns.
TEST(TurnLimits, ChainRoomHasTheSameBitsWhenFirstAskedAfterTurnsInPlace) {
  ChainDef def;
  def.rakes = 6;
  def.max_joint_angle = 0.6;
  Chain eager(def, {{0.0, 0.0}, 0.0});
  Chain lazy(def, {{0.0, 0.0}, 0.0});
  Rng rng(19);
  int turns_cut = 0;
  for (int move = 0; move < 400; ++move) {
    if (rng.Uniform() < 0.4) {
      const double distance = rng.Uniform(0.005, 0.05);
      eager.Forward(distance);
      lazy.Forward(distance);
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

}  // namespace
}  // namespace centibug

// Observation::allowed_turn: the head's turn limits, worked out on first ask.
#include <optional>
#include <stdexcept>
#include <utility>

#include "centibug/planner.h"

namespace centibug {

struct TurnLimits::State {
  std::function<double(int)> compute;  // empty once expired
  std::function<bool(int, const Test&)> passes;
  std::optional<double> ccw;
  std::optional<double> cw;
};

TurnLimits::TurnLimits(double ccw, double cw) : state_(std::make_shared<State>()) {
  state_->ccw = ccw;
  state_->cw = cw;
}

TurnLimits::TurnLimits(std::function<double(int sign)> compute,
                       std::function<bool(int sign, const Test& test)> passes)
    : state_(std::make_shared<State>()) {
  state_->compute = std::move(compute);
  state_->passes = std::move(passes);
}

void TurnLimits::Expire() {
  if (!state_) return;
  state_->compute = nullptr;
  state_->passes = nullptr;
}

bool TurnLimits::Passes(double turn, const Test& test) const {
  const int sign = turn >= 0.0 ? +1 : -1;
  if (state_ && state_->passes && !(sign >= 0 ? state_->ccw : state_->cw)) {
    return state_->passes(sign, test);
  }
  return test(Get(sign));
}

double TurnLimits::Get(int sign) const {
  if (!state_) return 0.0;
  std::optional<double>& value = sign >= 0 ? state_->ccw : state_->cw;
  if (!value) {
    if (!state_->compute) {
      throw std::logic_error(
          "Observation::allowed_turn asked after its step: the chain has moved on");
    }
    value = state_->compute(sign);
  }
  return *value;
}

}  // namespace centibug

// Observation::allowed_turn: the head's turn limits, worked out on first ask.
#include <optional>
#include <stdexcept>
#include <utility>

#include "centibug/planner.h"

namespace centibug {

struct TurnLimits::State {
  std::function<double(int)> compute;  // empty once expired
  std::optional<double> ccw;
  std::optional<double> cw;
};

TurnLimits::TurnLimits(double ccw, double cw) : state_(std::make_shared<State>()) {
  state_->ccw = ccw;
  state_->cw = cw;
}

TurnLimits::TurnLimits(std::function<double(int sign)> compute)
    : state_(std::make_shared<State>()) {
  state_->compute = std::move(compute);
}

void TurnLimits::Expire() {
  if (state_) state_->compute = nullptr;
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

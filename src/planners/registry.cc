// The explicit planner registry: one line per planner (no static self-registration, which a
// static library would silently drop).
#include <algorithm>
#include <cmath>
#include <deque>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/planner.h"

#include "planners/calibration.h"
#include "planners/common/body_guard.h"
#include "planners/common/scan_localizer.h"
#include "planners/family.h"
#include "planners/mcsb.h"

namespace centibug {

namespace {

std::unique_ptr<Planner> MakeMcsb(const PlannerParams& params) {
  return std::make_unique<planners::McsbPlanner>(planners::McsbParamsFrom(params));
}

}  // namespace

const std::vector<PlannerInfo>& PlannerRegistry() {
  static const std::vector<PlannerInfo> registry = [] {
    std::vector<PlannerInfo> all;
    all.push_back(
        {"mcsb",
         "Modified Critical-SnakeBug: open points, sub-goals, critical point, SAFE_POINT for a "
         "multi-rake robot",
         "S. K. Das, A. K. Dutta, S. K. Debnath, IAES Int. J. Artificial Intelligence 8(2), "
         "2019, 95-106, doi:10.11591/ijai.v8.i2.pp95-106",
         planners::McsbParamSpecs(), &MakeMcsb});
    for (auto* group : {&planners::BoundaryBugPlanners, &planners::RangeBugPlanners,
                        &planners::ReactivePlanners, &planners::CalibrationPlanners}) {
      for (PlannerInfo& info : group()) all.push_back(std::move(info));
    }
    return all;
  }();
  return registry;
}

namespace {

// A deque keeps the address of every entry while others are added.
struct UserRegistry {
  std::mutex mutex;
  std::deque<PlannerInfo> planners;
};

UserRegistry& Users() {
  static UserRegistry users;
  return users;
}

}  // namespace

void RegisterPlanner(PlannerInfo info, bool replace) {
  if (info.name.empty()) throw std::invalid_argument("a planner needs a name");
  if (!info.make) throw std::invalid_argument("planner '" + info.name + "' has no factory");
  for (const PlannerInfo& builtin : PlannerRegistry()) {
    if (builtin.name == info.name) {
      throw std::invalid_argument("'" + info.name + "' is a built-in planner");
    }
  }
  UserRegistry& users = Users();
  const std::lock_guard<std::mutex> lock(users.mutex);
  for (PlannerInfo& existing : users.planners) {
    if (existing.name != info.name) continue;
    if (!replace) {
      throw std::invalid_argument("a planner named '" + info.name + "' is already registered");
    }
    existing = std::move(info);
    return;
  }
  users.planners.push_back(std::move(info));
}

std::vector<std::string> UserPlannerNames() {
  UserRegistry& users = Users();
  const std::lock_guard<std::mutex> lock(users.mutex);
  std::vector<std::string> names;
  for (const PlannerInfo& info : users.planners) names.push_back(info.name);
  return names;
}

const PlannerInfo* FindPlanner(const std::string& name) {
  for (const PlannerInfo& info : PlannerRegistry()) {
    if (info.name == name) return &info;
  }
  UserRegistry& users = Users();
  const std::lock_guard<std::mutex> lock(users.mutex);
  for (const PlannerInfo& info : users.planners) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

PlannerParams ResolveParams(const PlannerInfo& info, const PlannerParams& given) {
  PlannerParams resolved;
  for (const ParamSpec& spec : info.params) resolved[spec.name] = spec.default_value;
  for (const auto& [name, value] : given) {
    const auto spec = std::find_if(info.params.begin(), info.params.end(),
                                   [&n = name](const ParamSpec& s) { return s.name == n; });
    if (spec == info.params.end()) {
      std::ostringstream known;
      for (const ParamSpec& s : info.params) known << (known.tellp() > 0 ? ", " : "") << s.name;
      throw std::invalid_argument("unknown parameter '" + ClipValue(name) + "' for planner '" +
                                  info.name + "' (expected one of: " + known.str() + ")");
    }
    const bool special = spec->special_value && value == *spec->special_value;
    if (!special && (!std::isfinite(value) || value < spec->min_value || value > spec->max_value)) {
      std::ostringstream message;
      message << "parameter '" << name << "' must be in [" << spec->min_value << ", "
              << spec->max_value << "] " << spec->unit << ", got " << value;
      throw std::invalid_argument(message.str());
    }
    if (spec->unit == "bool" && value != 0.0 && value != 1.0) {
      throw std::invalid_argument("parameter '" + name + "' is a boolean: use 0 or 1");
    }
    if (spec->unit == "count" && !special && value != std::floor(value)) {
      std::ostringstream message;
      message << "parameter '" << name << "' is a count: use a whole number, got " << value;
      throw std::invalid_argument(message.str());
    }
    resolved[name] = value;
  }
  return resolved;
}

std::unique_ptr<Planner> MakePlanner(const std::string& name, const PlannerParams& given) {
  const PlannerInfo* info = FindPlanner(name);
  if (info == nullptr) throw std::invalid_argument("unknown planner '" + name + "'");
  std::unique_ptr<Planner> planner = info->make(ResolveParams(*info, given));
  // Built-in planners plan for the head; the guard keeps it out of its own chain, and with
  // drifting odometry they see their poses corrected against the scans (the guard too). A
  // user's planner is run as written (it may well mean to test exactly that).
  const std::vector<PlannerInfo>& built_in = PlannerRegistry();
  const bool is_built_in = std::any_of(built_in.begin(), built_in.end(),
                                       [&](const PlannerInfo& row) { return row.name == name; });
  if (!is_built_in) return planner;
  return planner_common::Localize(planner_common::GuardBody(std::move(planner)));
}

}  // namespace centibug

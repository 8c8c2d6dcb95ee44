// Registry rows of the range bug planners (see family.h).
#include <memory>

#include "planners/cpb.h"
#include "planners/csb.h"
#include "planners/family.h"
#include "planners/pointbug.h"

namespace centibug::planners {

namespace {

template <typename P>
std::unique_ptr<Planner> Make(const PlannerParams& params) {
  return std::make_unique<P>(params);
}

}  // namespace

std::vector<PlannerInfo> RangeBugPlanners() {
  std::vector<PlannerInfo> rows;
  rows.push_back({"pointbug",
                  "PointBug: to the sudden point with the least distance to the goal via it, "
                  "planned for the head's virtual circle",
                  "N. Buniyamin, W. A. J. Wan Ngah, Z. Mohamad, \"PointBug algorithm: a novel and "
                  "efficient approach for mobile robot\", ICCAS (ICROS) 2011",
                  PointBugParamSpecs(), &Make<PointBugPlanner>});
  rows.push_back({"cpb",
                  "Critical-PointBug: sub-goals of open points, critical point nearest the goal, "
                  "head's virtual circle",
                  "A. K. Dutta, S. K. Debnath, S. K. Das, IAES Int. J. Robotics and Automation "
                  "5(3), 2016, 182-189",
                  CpbParamSpecs(), &Make<CpbPlanner>});
  rows.push_back({"csb",
                  "Critical-SnakeBug: Critical-PointBug for a chain of point rakes (joint limit, "
                  "link sag, backtracking)",
                  "A. K. Dutta, S. K. Debnath, S. K. Das, \"Path-planning of snake-like robot in "
                  "presence of static obstacles using Critical-SnakeBug algorithm\", Advances in "
                  "Computer, Communication and Control, 449-458",
                  CsbParamSpecs(), &Make<CsbPlanner>});
  return rows;
}

}  // namespace centibug::planners

#include "proofs/plan_swaths.h"

#include "geometry/swath.h"

namespace clm {

namespace {

std::shared_ptr<const Region> swath_of(const Leg& leg, const Rational& f) {
  if (const auto* line = std::get_if<LineLeg>(&leg)) return std::make_shared<const Region>(line_swath(line->from, line->to, f));
  if (const auto* arc = std::get_if<ArcLeg>(&leg)) {
    return std::make_shared<const Region>(arc_swath(arc->center, arc->from, arc->to, arc->ccw, f));
  }
  return nullptr;
}

}  // namespace

PlanSwaths::PlanSwaths(const TeamPlan& team, const Rational& f) : f_(f) {
  for (std::size_t j = 0; j < team.size(); ++j) {
    const Plan& plan = team.uavs[j];
    legs_.push_back(plan.legs);
    swaths_.emplace_back();
    for (std::size_t i = 0; i < plan.legs.size(); ++i) {
      try {
        swaths_.back().push_back(swath_of(plan.legs[i], f));
      } catch (const UnrepresentableSwath& e) {
        throw UnrepresentableSwath(uav_field(team, j, "legs[" + std::to_string(i) + "]") + ": " + e.what());
      }
    }
  }
}

Region PlanSwaths::joined() const {
  std::vector<Region> all;
  for (const auto& uav : swaths_) {
    for (const auto& swath : uav) {
      if (swath) all.push_back(*swath);
    }
  }
  return Region::join_all(all);
}

bool PlanSwaths::built_for(const TeamPlan& team, const Rational& f) const {
  if (f != f_ || team.size() != legs_.size()) return false;
  for (std::size_t j = 0; j < team.size(); ++j) {
    if (team.uavs[j].legs != legs_[j]) return false;
  }
  return true;
}

}  // namespace clm

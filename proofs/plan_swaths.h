#pragma once
/// \file The exact swath of every moving leg of a team's plans, built once
/// per verification: the spatial verifier joins them into M, the temporal
/// verifier reads each leg's whole swath in M(t), and min-speed reuses them
/// at every speed it tries (a swath does not depend on the speed).

#include "geometry/region.h"
#include "planner/team_plan.h"

#include <memory>
#include <vector>

namespace clm {

class PlanSwaths {
 public:
  /// Throws UnrepresentableSwath naming the leg (`uavs[1].legs[3]: ...`).
  PlanSwaths(const TeamPlan& team, const Rational& f);

  /// The swath of UAV j's leg i; null for a hover (a hover's square is the
  /// end square of the leg before it, or the start square of the plan).
  const std::shared_ptr<const Region>& of(std::size_t j, std::size_t i) const { return swaths_.at(j).at(i); }
  /// M: the exact union of every swath.
  Region joined() const;
  /// Were these swaths built from exactly these legs and this f? Swaths of
  /// another plan would make a verifier certify the wrong plan, so a
  /// verifier handed swaths checks this before it reads them.
  bool built_for(const TeamPlan& team, const Rational& f) const;

 private:
  Rational f_;
  std::vector<std::vector<Leg>> legs_;
  std::vector<std::vector<std::shared_ptr<const Region>>> swaths_;
};

}  // namespace clm

// Ground-truth lane-change baselines the recommender is compared with. Both say change now
// (acceleration 0, timing 0) or not, per side.
#pragma once

#include "surround/common/perception_result.hpp"
#include "surround/lcm_eval/manoeuvre.hpp"
#include "surround/sim/world.hpp"

namespace surround::lcm_eval {

// MOBIL (Kesting, Treiber, Helbing 2007) with the ego's and the other drivers' IDM parameters.
struct MobilBaselineParams {
  double safe_deceleration = 4.0;  // b_safe [m/s^2]
  double politeness = 0.2;         // p [-]
  double threshold = 0.2;          // a_threshold [m/s^2]
};

// Accept a gap of at least max(min_gap, time_gap * closing speed) to the leader and follower.
struct TimeGapBaselineParams {
  double min_gap = 10.0;   // [m]
  double time_gap = 3.0;   // [s]
};

// Both baselines also require the target lane to exist and the boundary to be crossable here.
bool target_lane_open(const sim::World& world, Side side);
// `rule`: which vehicles count in a lane (the judge's rule, so the baselines see what it judges).
bool mobil_accepts(const sim::World& world, Side side, const MobilBaselineParams& params,
                   JudgeLanes rule = JudgeLanes::kOverlap);
bool time_gap_accepts(const sim::World& world, Side side, const TimeGapBaselineParams& params,
                      JudgeLanes rule = JudgeLanes::kOverlap);

}  // namespace surround::lcm_eval

#pragma once
// Recommender parameters for hand-made test scenes: fully observed (no unseen vehicle assumed at the
// edge of the sensors' reach), every vehicle predicted at constant speed (no drift or distance margins) and no
// optional vehicle rule (follower pulling out, leader changing, the ego's IDM, passed cars, intent by
// time to line crossing). Only what a test sets moves the plan; each rule has tests of its own.

#include "surround/lcm/lcm_params.hpp"

namespace surround::lcm::testing {

inline LcmParams fully_observed_constant_speed() {
  LcmParams p;
  p.observed_range_ahead = 1000.0;   // [m]
  p.observed_range_behind = 1000.0;  // [m]
  p.rss_other_accel = 0.0;           // [m/s^2]
  p.rss_ego_change_accel = 0.0;      // [m/s^2]
  p.rss_ego_return_decel = 0.0;      // [m/s^2]
  p.rss_follower_may_pass = false;
  p.rss_leader_may_change = false;
  p.rss_ego_idm = false;
  p.rss_passed_accel = 0.0;  // [m/s^2]
  p.lane_entry_time = 0.0;   // [s]
  p.rss_distance_margin = 0.0;  // [m] the bare RSS distance
  return p;
}

}  // namespace surround::lcm::testing

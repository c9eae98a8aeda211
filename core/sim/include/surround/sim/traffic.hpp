// Driver models: the Intelligent Driver Model for car following and MOBIL for lane changes.
//
//   IDM (Treiber, Hennecke, Helbing 2000):
//     a = a_max [1 - (v / v0)^delta - (s*(v, dv) / s)^2],  s* = s0 + max(0, v T + v dv / (2 sqrt(a_max b)))
//     with gap s to the leader and approach rate dv = v - v_leader.
//   MOBIL (Kesting, Treiber, Helbing 2007): change when
//     a~_c - a_c + p (a~_n - a_n + a~_o - a_o) > a_threshold (+/- keep-right bias)
//     and the new follower's a~_n >= -b_safe (safety), where c is the changing vehicle,
//     n the new follower and o the old follower; "~" marks values after the change.
#pragma once

#include <limits>

#include "surround/common/status.hpp"

namespace surround::sim {

struct IdmParams {
  double desired_speed = 30.0;           // v0 [m/s]
  double time_headway = 1.4;             // T [s]
  double minimum_gap = 2.0;              // s0 [m]
  double max_acceleration = 1.4;         // a [m/s^2]
  double comfortable_deceleration = 2.0; // b [m/s^2]
  double exponent = 4.0;                 // delta [-]
};

struct MobilParams {
  double politeness = 0.3;             // p [-]
  double safe_deceleration = 4.0;      // b_safe [m/s^2] the new follower must not brake harder
  double threshold = 0.2;              // a_threshold [m/s^2]
  double keep_right_bias = 0.1;        // [m/s^2] added to a right change's incentive, taken from a left one
  double min_duration = 4.0;           // [s] of the lateral manoeuvre
  double max_duration = 6.0;           // [s]
  double cooldown = 4.0;               // [s] after a change before the next decision
};

Status validate(const IdmParams& params, const char* prefix);
Status validate(const MobilParams& params, const char* prefix);

constexpr double kNoLeaderGap = std::numeric_limits<double>::infinity();

// IDM acceleration [m/s^2] at speed [m/s] with bumper-to-bumper gap [m] to a leader moving at
// leader_speed [m/s]; gap = kNoLeaderGap for a free road.
double idm_acceleration(const IdmParams& p, double speed, double gap, double leader_speed);

// The IDM equilibrium speed [m/s] for a gap [m] behind a leader at the same speed (bisection).
double idm_equilibrium_speed(const IdmParams& p, double gap);

// Lateral progress of a lane change, quintic smoothstep: 0 at tau = 0, 1 at tau = 1, with zero
// velocity and acceleration at both ends. tau = elapsed / duration.
double lane_change_profile(double tau);
double lane_change_profile_rate(double tau);  // d profile / d tau

}  // namespace surround::sim

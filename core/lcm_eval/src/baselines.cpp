#include "surround/lcm_eval/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "surround/lcm_eval/manoeuvre.hpp"
#include "surround/sim/traffic.hpp"

namespace surround::lcm_eval {

namespace {

int direction_of(Side side) { return side == Side::kLeft ? -1 : +1; }

// The nearest vehicle occupying `lane` ahead of (or behind) vehicle `of`, by station.
std::optional<std::size_t> neighbour(const sim::World& w, int lane, std::size_t of, bool ahead, JudgeLanes rule) {
  std::optional<std::size_t> best;
  const double s = w.vehicles[of].station;
  for (std::size_t i = 0; i < w.vehicles.size(); ++i) {
    if (i == of || !in_lane(w, w.vehicles[i], lane, rule)) continue;
    const double ds = w.vehicles[i].station - s;
    if (ahead ? ds < 0.0 : ds >= 0.0) continue;
    if (!best || std::abs(ds) < std::abs(w.vehicles[*best].station - s)) best = i;
  }
  return best;
}

// IDM acceleration [m/s^2] of vehicle i behind `leader` (none = free road).
double idm_of(const sim::World& w, std::size_t i, std::optional<std::size_t> leader) {
  const sim::Vehicle& v = w.vehicles[i];
  if (!leader) return sim::idm_acceleration(v.idm, v.speed, sim::kNoLeaderGap, v.speed);
  const sim::Vehicle& l = w.vehicles[*leader];
  return sim::idm_acceleration(v.idm, v.speed, std::max(longitudinal_gap(v, l), 0.1), l.speed);
}

}  // namespace

bool target_lane_open(const sim::World& world, Side side) {
  const sim::Vehicle& ego = world.ego();
  const int direction = direction_of(side);
  const int target = ego.lane + direction;
  if (!world.road->lane_exists(target, ego.station) || world.road->lane_end(target)) return false;
  return world.road->crossable(direction < 0 ? ego.lane : ego.lane + 1, ego.station);
}

bool mobil_accepts(const sim::World& w, Side side, const MobilBaselineParams& p, JudgeLanes rule) {
  if (!target_lane_open(w, side)) return false;
  const sim::Vehicle& ego = w.ego();
  const int target = ego.lane + direction_of(side);
  const auto old_leader = neighbour(w, ego.lane, 0, true, rule);
  const auto old_follower = neighbour(w, ego.lane, 0, false, rule);
  const auto new_leader = neighbour(w, target, 0, true, rule);
  const auto new_follower = neighbour(w, target, 0, false, rule);
  // A vehicle alongside leaves no gap at all.
  if (new_leader && longitudinal_gap(ego, w.vehicles[*new_leader]) <= 0.0) return false;
  if (new_follower && longitudinal_gap(ego, w.vehicles[*new_follower]) <= 0.0) return false;
  // Kesting 2007, Eq. 1-2: safety a~_n >= -b_safe, incentive a~_c - a_c + p (a~_n - a_n + a~_o - a_o) > a_th.
  double a_n = 0.0, a_n_after = 0.0, a_o = 0.0, a_o_after = 0.0;
  if (new_follower) {
    a_n = idm_of(w, *new_follower, new_leader);
    a_n_after = idm_of(w, *new_follower, std::size_t{0});
    if (a_n_after < -p.safe_deceleration) return false;
  }
  if (old_follower) {
    a_o = idm_of(w, *old_follower, std::size_t{0});
    a_o_after = idm_of(w, *old_follower, old_leader);
  }
  const double a_c = idm_of(w, 0, old_leader);
  const double a_c_after = idm_of(w, 0, new_leader);
  const double incentive = a_c_after - a_c + p.politeness * (a_n_after - a_n + a_o_after - a_o);
  return incentive > p.threshold;
}

bool time_gap_accepts(const sim::World& w, Side side, const TimeGapBaselineParams& p, JudgeLanes rule) {
  if (!target_lane_open(w, side)) return false;
  const sim::Vehicle& ego = w.ego();
  const int target = ego.lane + direction_of(side);
  if (const auto l = neighbour(w, target, 0, true, rule)) {
    const sim::Vehicle& v = w.vehicles[*l];
    if (longitudinal_gap(ego, v) < std::max(p.min_gap, p.time_gap * std::max(0.0, ego.speed - v.speed))) return false;
  }
  if (const auto f = neighbour(w, target, 0, false, rule)) {
    const sim::Vehicle& v = w.vehicles[*f];
    if (longitudinal_gap(ego, v) < std::max(p.min_gap, p.time_gap * std::max(0.0, v.speed - ego.speed))) return false;
  }
  return true;
}

}  // namespace surround::lcm_eval

#include "surround/lcm/recommender.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "surround/lcm/cost_terms.hpp"

namespace surround::lcm {

namespace {

// A vehicle reduced to what the cost needs, along the lane.
struct LaneVehicle {
  double offset = 0.0;  // [m] its centre relative to the ego's centre, ahead positive
  double speed = 0.0;   // [m/s] over ground along z
  double length = 0.0;  // [m]
  double sigma_offset = 0.0;  // [m] standard deviation of `offset` (its track's z variance)
  double sigma_speed = 0.0;   // [m/s] ... of `speed` (its track's vz variance)
  double accel = 0.0;         // [m/s^2] its estimated acceleration along z (rss_track_acceleration), else 0
};

struct DirectionInput {
  const dpdm::DrivabilityMap* map = nullptr;
  const std::vector<CellCost>* ego_lane_costs = nullptr;  // precomputed, or null
  const LcmParams* params = nullptr;
  const ManeuverContext* context = nullptr;
  const std::vector<LaneVehicle>* ego_lane = nullptr;
  const std::vector<LaneVehicle>* target_lane = nullptr;
  const std::vector<LaneVehicle>* beyond_lane = nullptr;  // the lane past the target lane, or null
  const std::array<LaneVehicle, 2>* unseen = nullptr;  // assumed vehicles at the sensors' reach (RSS only)
  int target_lane_index = 0;  // -1 left, +1 right
  int direction = 1;          // +1 forward, -1 rearward
  double ego_speed = 0.0;     // [m/s]
  std::uint32_t disabled = 0;  // Check bits left out (explain_invalid)
  bool off(Check check) const { return (disabled & check) != 0; }
};

// Algorithm 2's loop body for cell (i, j): spatial + distance + dynamics cost.
// `wait` [s]: for j = 0, hold the current speed this long before changing (0: change now).
// `preparation` [s]: for j > 0 in the target lane, reach the cell in this time instead of
// preparation_time (then the ego lane's vehicles are checked for this preparation too); < 0: preparation_time.
CellCost evaluate_cell(const DirectionInput& in, bool in_target_lane, int j, double wait = 0.0,
                       double preparation = -1.0) {
  const dpdm::DrivabilityMap& map = *in.map;
  const LcmParams& p = *in.params;
  const int lane = in_target_lane ? in.target_lane_index : 0;
  const int row = map.ego_row() + in.direction * j;
  CellCost c;
  c.available = map.has_cell(row, lane);
  if (!c.available) return c;
  if (!in_target_lane && j == 0) return c;  // the ego's own cell: where it is, no cost

  const dpdm::MapCell& cell = map.cell(row, lane);
  double probability = cell.probability_drivable;
  // After a wait the cell's occupants have moved on: its vehicles are judged by the predictions
  // below (Eq. 7.12, RSS), its legality by P(D | L).
  if (wait > 0.0) probability = cell.probability_given_lanes;
  if (in_target_lane ? in.off(kCheckSpatialTarget) || (in.off(kCheckSpatialTargetLag) && !cell.occupied && cell.lane_passable)
                     : in.off(kCheckSpatialEgo)) {
    probability = 1.0;
  }
  // A merge: the ego lane does not go on past its end.
  if (!in_target_lane && map.row_start_z(row + 1) > in.context->ego_lane_end) probability = 0.0;
  c.spatial = spatial_cost(probability, p.spatial_cost_gain);  // Eq. 7.9

  // Eq. 7.10-7.11: reach the cell j cells ahead (or behind) of constant speed within t; the cell
  // beside the ego needs no preparation (a constant-velocity change, now or after `wait`).
  const double distance = in.direction * j * map.cell_length();  // [m] D_j in the moving frame
  const bool own_preparation = in_target_lane && j > 0 && preparation >= 0.0;
  const double t_j = own_preparation ? preparation : p.preparation_time;  // [s]
  c.preparation_time = j == 0 ? wait : t_j;
  c.preparation_acceleration = j == 0 ? 0.0 : distance_acceleration(distance, t_j);
  c.distance = distance_cost(c.preparation_acceleration, distance);
  bool feasible = std::abs(c.preparation_acceleration) <= p.max_acceleration || in.off(kCheckPreparationLimit);
  if (own_preparation && feasible && !in.off(kCheckEgoLaneGap)) {
    // The ego-lane cells on the way were judged for preparation_time; this manoeuvre is quicker.
    for (const LaneVehicle& v : *in.ego_lane) {
      if (!keeps_gap_while_preparing(v.offset, v.speed, v.length, in.ego_speed, c.preparation_acceleration, t_j, p)) {
        feasible = false;
        break;
      }
    }
  }

  // Eq. 7.12 against the vehicles of the cell's lane, at the moment the ego would reach the cell:
  // everything predicted at constant speed over the preparation time.
  const double speed_there = in.ego_speed + c.preparation_acceleration * c.preparation_time;  // [m/s]
  double dynamics = 0.0;
  double strongest_up = 0.0, strongest_down = 0.0;  // [m/s^2] a_safe > 0 and < 0 demanded
  double up_time = 0.0, down_time = 0.0;            // [s]
  const std::vector<LaneVehicle>& vehicles = in_target_lane ? *in.target_lane : *in.ego_lane;
  for (const LaneVehicle& v : vehicles) {
    if (!in_target_lane && feasible && !in.off(kCheckEgoLaneGap) &&
        !keeps_gap_while_preparing(v.offset, v.speed, v.length, in.ego_speed, c.preparation_acceleration,
                                   c.preparation_time, p)) {
      feasible = false;
    }
    const double offset_there = v.offset + (v.speed - in.ego_speed) * c.preparation_time - distance;
    const SafeDynamics s = safe_dynamics(offset_there, v.speed, v.length, speed_there, p);
    if (!s.feasible && !in.off(kCheckSafeDynamics)) feasible = false;
    if (!s.pertinent) continue;
    dynamics += s.cost;
    if (s.acceleration > strongest_up) {
      strongest_up = s.acceleration;
      up_time = s.time;
    }
    if (s.acceleration < strongest_down) {
      strongest_down = s.acceleration;
      down_time = s.time;
    }
  }
  // A leader that asks for braking and a follower that asks for acceleration squeeze the gap shut.
  if (strongest_up > 0.0 && strongest_down < 0.0 && !in.off(kCheckSafeDynamics)) feasible = false;
  c.safe_acceleration = strongest_up > 0.0 ? strongest_up : strongest_down;
  c.safe_time = strongest_up > 0.0 ? up_time : down_time;
  // RSS, for the manoeuvre this cell would recommend: a_j + a_safe for max(t_j, t_safe), then the change.
  const bool rss_checked = in_target_lane && p.rss_enabled && feasible;
  if (rss_checked) {  // (an infeasible cell stays so)
    const double acceleration = c.preparation_acceleration + c.safe_acceleration;  // [m/s^2]
    const double time = std::max(c.preparation_time, c.safe_time);                 // [s]
    // Within a lane vehicles keep their order, so the nearest ones ahead and behind when the change
    // starts stand between the ego and every other: only vehicles within lane_order_margin of those
    // are checked (the margin covers duplicate or mislocated tracks). The order is the one at the
    // start (predicted at constant speed), not now: a vehicle the ego passes while preparing no
    // longer shields the ones beyond it. An unseen vehicle at the edge of the sensors' reach
    // matters only on a side where none is seen at the start.
    // [m] the ego's travel over the preparation (as keeps_rss_distance: speed floored at 0)
    const double v_end = in.ego_speed + acceleration * time;
    const double prep_travel = v_end >= 0.0 || acceleration >= 0.0
                                   ? in.ego_speed * time + 0.5 * acceleration * time * time
                                   : in.ego_speed * in.ego_speed / (-2.0 * acceleration);
    auto offset_at_start = [&](const LaneVehicle& v) { return v.offset + std::max(v.speed, 0.0) * time - prep_travel; };
    double nearest_ahead = std::numeric_limits<double>::infinity();    // [m] offsets at the start
    double nearest_behind = -std::numeric_limits<double>::infinity();
    for (const LaneVehicle& v : vehicles) {
      const double at_start = offset_at_start(v);
      if (at_start >= 0.0) {
        nearest_ahead = std::min(nearest_ahead, at_start);
      } else {
        nearest_behind = std::max(nearest_behind, at_start);
      }
    }
    // rss_ego_idm: the ego's driver during the change follows the nearest vehicle ahead when the
    // change starts, in the target lane and (checking a follower) in the ego lane too.
    EgoDriver leader_check, follower_check;
    if (p.rss_ego_idm) {
      const double cruise = std::isfinite(in.context->ego_cruise_speed) ? in.context->ego_cruise_speed : in.ego_speed;
      leader_check.cruise_speed = cruise;
      follower_check.cruise_speed = cruise;
      auto nearest_ahead_at_start = [&](const std::vector<LaneVehicle>& lane) -> const LaneVehicle* {
        const LaneVehicle* best = nullptr;
        double best_offset = std::numeric_limits<double>::infinity();
        for (const LaneVehicle& v : lane) {
          const double at_start = v.offset + std::max(v.speed, 0.0) * time - prep_travel;
          if (at_start > 0.0 && at_start < best_offset) {
            best_offset = at_start;
            best = &v;
          }
        }
        return best;
      };
      for (const std::vector<LaneVehicle>* lane : {in.target_lane, in.ego_lane}) {
        if (!lane) continue;
        if (const LaneVehicle* l = nearest_ahead_at_start(*lane)) {
          follower_check.leaders[follower_check.leader_count++] = {l->offset, l->speed, l->length};
        }
      }
    }
    auto check = [&](const LaneVehicle& v, Check kind) {
      if (!feasible || in.off(kind)) return;
      // Ahead or behind as the change starts (as keeps_rss_distance decides it).
      const bool ahead_at_start = v.offset + std::max(v.speed, 0.0) * time - prep_travel >= 0.0;
      const EgoDriver* driver = p.rss_ego_idm ? (ahead_at_start ? &leader_check : &follower_check) : nullptr;
      // Alongside or ahead now (its front beyond the ego's rear), behind as the change starts: passed
      // while preparing. A slow car beside the ego is passed just like one ahead (urban seed 412 of
      // surround-eval-lcm: a car 0.03 m behind the ego's centre at 4.7 m/s, accelerating).
      const bool alongside_or_ahead = v.offset + 0.5 * (v.length + p.ego_length) > 0.0;
      // rss_track_sigmas: the state checked is moved toward the ego by its track's uncertainty
      // (ahead: nearer and slower; behind: nearer and faster).
      LaneVehicle w = v;
      if (p.rss_track_sigmas > 0.0) {
        const double toward = ahead_at_start ? -1.0 : 1.0;
        w.offset += toward * p.rss_track_sigmas * v.sigma_offset;
        w.speed = std::max(0.0, v.speed + toward * p.rss_track_sigmas * v.sigma_speed);
      }
      if (alongside_or_ahead && !ahead_at_start && p.rss_passed_accel > p.rss_other_accel && !in.off(kCheckRssPassed)) {
        // Passed while preparing: it may speed up harder (and then not be passed at all).
        LcmParams passed = p;
        passed.rss_other_accel = p.rss_passed_accel;
        if (!keeps_rss_distance(w.offset, w.speed, w.length, in.ego_speed, acceleration, time, passed, driver)) {
          feasible = false;
        }
        return;
      }
      if (!keeps_rss_distance(w.offset, w.speed, w.length, in.ego_speed, acceleration, time, p, driver, w.accel)) {
        feasible = false;
      }
    };
    for (const LaneVehicle& v : vehicles) {
      const double at_start = offset_at_start(v);
      if (at_start >= 0.0 ? at_start <= nearest_ahead + p.lane_order_margin
                          : at_start >= nearest_behind - p.lane_order_margin) {
        check(v, at_start >= 0.0 ? kCheckRssTargetAhead : kCheckRssTargetBehind);
      }
    }
    // A manoeuvre that slows the ego invites its follower to pull out and pass, into the very
    // lane the ego is heading for: the nearest ego-lane vehicle behind is checked as if there.
    if (p.rss_follower_may_pass && acceleration < p.rss_follower_pass_below && in.ego_lane) {
      const LaneVehicle* follower = nullptr;
      for (const LaneVehicle& v : *in.ego_lane) {
        if (v.offset < 0.0 && (!follower || v.offset > follower->offset)) follower = &v;
      }
      if (follower) check(*follower, kCheckRssFollower);
    }
    // Likewise a manoeuvre that speeds the ego up toward its ego-lane leader, which may itself
    // change into the target lane meanwhile: the nearest ego-lane vehicle ahead is checked as if there.
    if (p.rss_leader_may_change && acceleration > p.rss_leader_change_above && in.ego_lane) {
      const LaneVehicle* leader = nullptr;
      for (const LaneVehicle& v : *in.ego_lane) {
        if (v.offset >= 0.0 && (!leader || v.offset < leader->offset)) leader = &v;
      }
      if (leader) check(*leader, kCheckRssLeader);
    }
    // Vehicles of the lane beyond may change into the target lane from the other side: its nearest
    // ones ahead and behind are checked as if there.
    if (p.rss_beyond_lane_may_enter && in.beyond_lane) {
      const LaneVehicle* ahead = nullptr;
      const LaneVehicle* behind = nullptr;
      for (const LaneVehicle& v : *in.beyond_lane) {
        if (v.offset >= 0.0) {
          if (!ahead || v.offset < ahead->offset) ahead = &v;
        } else if (!behind || v.offset > behind->offset) {
          behind = &v;
        }
      }
      if (ahead) check(*ahead, kCheckRssBeyond);
      if (behind) check(*behind, kCheckRssBeyond);
    }
    if (in.unseen) {
      for (const LaneVehicle& v : *in.unseen) {
        if (v.offset >= 0.0 ? !std::isfinite(nearest_ahead) : !std::isfinite(nearest_behind)) check(v, kCheckRssUnseen);
      }
    }
  }
  c.rss_rejected = rss_checked && !feasible;
  c.feasible = feasible;
  c.dynamics = feasible ? dynamics : p.infeasible_cost;
  c.local = c.spatial + c.distance + c.dynamics;
  return c;
}

// The target-lane cell beside the ego: a change now, or, when that is infeasible, the first wait
// of wait_step, 2 wait_step, ... <= max_wait_time at constant speed that makes it feasible (a
// faster car passes first, a gap opens). Waiting costs wait_cost per second. An extension of
// Algorithm 2, whose cells are otherwise reached in a fixed preparation time.
CellCost evaluate_target_beside(const DirectionInput& in) {
  const LcmParams& p = *in.params;
  CellCost now = evaluate_cell(in, true, 0);
  if (now.feasible || !now.available || p.wait_step <= 0.0) return now;
  for (double wait = p.wait_step; wait <= p.max_wait_time + 1e-9; wait += p.wait_step) {
    CellCost later = evaluate_cell(in, true, 0, wait);
    if (!later.feasible) continue;
    later.distance += p.wait_cost * wait;
    later.local += p.wait_cost * wait;
    return later;
  }
  return now;
}

// Target-lane cell j > 0: reached in preparation_time, or, when only the RSS check rejects that, in
// the first of preparation_time - preparation_time_step, - 2 steps, ... >= min_preparation_time that
// is feasible (a shorter manoeuvre leaves less time for the other vehicles' drift). An extension of
// Algorithm 2.
CellCost evaluate_target_cell(const DirectionInput& in, int j) {
  const LcmParams& p = *in.params;
  CellCost c = evaluate_cell(in, true, j);
  if (!c.rss_rejected || p.preparation_time_step <= 0.0) return c;
  for (double t = p.preparation_time - p.preparation_time_step; t >= p.min_preparation_time - 1e-9;
       t -= p.preparation_time_step) {
    CellCost quicker = evaluate_cell(in, true, j, 0.0, t);
    if (quicker.feasible) return quicker;
  }
  return c;
}

// `beside`: evaluate_target_beside(in), which is the same in both directions (computed once per side).
ManeuverPlan plan_direction(const DirectionInput& in, bool side_usable, const CellCost& beside) {
  const LcmParams& p = *in.params;
  const int n = p.search_cells;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ManeuverPlan plan;
  plan.target_lane = in.target_lane_index;
  plan.ego_row = in.map->ego_row();
  plan.direction = in.direction;
  std::vector<bool>& switched_here = plan.switched_at;
  switched_here.assign(n + 1, false);
  for (int i = 0; i < 2; ++i) {
    plan.cells[i].assign(n + 1, CellCost{});
    plan.cumulative[i].assign(n + 1, kInf);
  }
  if (!side_usable) return plan;

  // Algorithm 2. cost(0, 0): the ego's cell; cost(1, 0): change lanes right beside it.
  plan.cells[0][0] = evaluate_cell(in, false, 0);
  plan.cumulative[0][0] = 0.0;
  plan.cells[1][0] = beside;
  if (plan.cells[1][0].available) {
    plan.cumulative[1][0] = plan.cells[1][0].local;
    switched_here[0] = true;
  }
  for (int j = 1; j <= n; ++j) {
    const CellCost ego_cell = in.ego_lane_costs ? (*in.ego_lane_costs)[j] : evaluate_cell(in, false, j);
    const CellCost target_cell = evaluate_target_cell(in, j);
    if (!ego_cell.available || !target_cell.available) break;
    plan.cells[0][j] = ego_cell;
    plan.cells[1][j] = target_cell;
    plan.cumulative[0][j] = plan.cumulative[0][j - 1] + ego_cell.local;  // stay in the ego lane
    const double switch_here = plan.cumulative[0][j];                    // B: switch lanes at j
    const double stay = plan.cumulative[1][j - 1];                       // A: continue in the target lane
    switched_here[j] = switch_here <= stay;
    plan.cumulative[1][j] = std::min(switch_here, stay) + target_cell.local;
  }

  int best = -1;
  for (int j = 0; j <= n; ++j) {
    if (plan.cumulative[1][j] < (best < 0 ? kInf : plan.cumulative[1][best])) best = j;
  }
  if (best < 0) return plan;

  const CellCost& target = plan.cells[1][best];
  plan.cost = plan.cumulative[1][best];
  plan.acceleration = target.preparation_acceleration + target.safe_acceleration;
  plan.timing = std::max(target.preparation_time, target.safe_time);
  plan.target_offset = in.direction * best;
  plan.target_row = in.map->ego_row() + plan.target_offset;
  plan.valid = in.off(kCheckCostLimit) ? plan.cost < p.infeasible_cost : plan.cost <= p.max_valid_cost;

  plan.path = plan.path_to(best);
  return plan;
}

Recommendation to_recommendation(const ManeuverPlan& plan, Side side, ManeuverKind kind, bool usable) {
  Recommendation r;
  r.side = side;
  r.kind = kind;
  r.valid = usable && plan.valid;
  r.cost = plan.cost;
  r.acceleration = plan.acceleration;
  r.timing = plan.timing;
  r.target_row = plan.target_row;
  return r;
}

}  // namespace

std::vector<PathCell> ManeuverPlan::path_to(int j) const {
  if (j < 0 || j >= static_cast<int>(switched_at.size()) || !std::isfinite(cumulative[1][j])) return {};
  // Back-track: along the target lane while the cell was reached by staying, then the ego lane.
  std::vector<PathCell> reversed;
  while (j > 0 && !switched_at[j]) {
    reversed.push_back({target_lane, ego_row + direction * j});
    --j;
  }
  reversed.push_back({target_lane, ego_row + direction * j});
  for (; j >= 0; --j) reversed.push_back({0, ego_row + direction * j});
  return {reversed.rbegin(), reversed.rend()};
}

std::array<SidePlan, 2> plan_maneuvers(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                       const ManeuverContext& context) {
  return plan_maneuvers(map, ego_speed, params, context, 0u);
}

std::array<SidePlan, 2> plan_maneuvers(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                       const ManeuverContext& context, std::uint32_t disabled_checks) {
  std::array<SidePlan, 2> plans;
  const bool entry_rules = (disabled_checks & kCheckLaneEntry) == 0;
  plans[0].side = Side::kLeft;
  plans[1].side = Side::kRight;
  const bool inputs_sane = std::isfinite(ego_speed) && ego_speed >= 0.0 && validate(params).ok();

  // Vehicles by lane, relative to the ego's centre.
  const int m = map.lanes_per_side();
  // Per-thread scratch, so that an update allocates nothing once warm.
  thread_local std::vector<std::vector<LaneVehicle>> by_lane;
  by_lane.resize(2 * m + 1);
  for (std::vector<LaneVehicle>& lane : by_lane) lane.clear();
  const dpdm::LaneGeometry& geometry = map.geometry();
  std::array<double, dpdm::kMaxBoundaries> xs{}, xs_ahead{};  // [m] boundary x at z and z + 1 m
  for (const dpdm::MapObject& o : map.objects()) {
    if (o.lane == kLaneUnknown || o.lane < -m || o.lane > m) continue;
    const Eigen::Matrix4d& cov = o.object.covariance;  // (x, vx, z, vz)
    double accel = 0.0;  // [m/s^2]
    if (params.rss_track_acceleration && context.track_accelerations) {
      if (const auto a = context.track_accelerations->acceleration(o.object.track_id)) {
        accel = std::clamp(*a, -params.rss_max_accel, params.rss_max_accel);
      }
    }
    const LaneVehicle vehicle{o.object.position.y() - params.ego_centre_z, o.object.velocity.y(), o.object.length,
                              std::sqrt(std::max(cov(2, 2), 0.0)), std::sqrt(std::max(cov(3, 3), 0.0)), accel};
    by_lane[o.lane + m].push_back(vehicle);
    if (!entry_rules) continue;
    // A vehicle about to enter a neighbouring lane is already there for the recommender: its side
    // near that lane's edge, or its velocity relative to the lane's direction pointing to it.
    const double z = o.object.position.y();
    geometry.boundaries_x(z, xs.data());
    geometry.boundaries_x(z + 1.0, xs_ahead.data());
    const double left_edge = xs[o.lane + m], right_edge = xs[o.lane + m + 1];                     // [m]
    const double slope = 0.5 * (xs_ahead[o.lane + m] + xs_ahead[o.lane + m + 1] - left_edge - right_edge);  // dx/dz
    const double lateral_speed = o.object.velocity.x() - slope * o.object.velocity.y();  // [m/s] right positive
    const double half_width = 0.5 * o.object.width;                                       // [m]
    const double to_left_edge = o.object.position.x() - half_width - left_edge;     // [m] side to the line
    const double to_right_edge = right_edge - (o.object.position.x() + half_width);  // [m]
    // Time to line crossing below lane_entry_time (intent: it may be there within the manoeuvre).
    auto crosses_within = [&](double distance, double speed_toward) {
      return params.lane_entry_time > 0.0 && speed_toward >= params.lane_entry_time_min_speed &&
             distance < params.lane_entry_time * speed_toward;
    };
    const bool to_left = to_left_edge < params.lane_entry_margin || lateral_speed < -params.lane_entry_speed ||
                         crosses_within(to_left_edge, -lateral_speed);
    const bool to_right = to_right_edge < params.lane_entry_margin || lateral_speed > params.lane_entry_speed ||
                          crosses_within(to_right_edge, lateral_speed);
    if (to_left && o.lane - 1 >= -m) by_lane[o.lane - 1 + m].push_back(vehicle);
    if (to_right && o.lane + 1 <= m) by_lane[o.lane + 1 + m].push_back(vehicle);
  }
  static const std::vector<LaneVehicle> kNone;
  // Nothing is known beyond the sensors' reach: assume a vehicle right there, closing on the ego.
  constexpr double kUnseenLength = 4.5;  // [m] a car
  const double safe_speed = std::isfinite(ego_speed) ? std::max(ego_speed, 0.0) : 0.0;
  const std::array<LaneVehicle, 2> unseen{{
      {params.observed_range_ahead + 0.5 * kUnseenLength, std::max(safe_speed - params.unseen_closing_speed, 0.0),
       kUnseenLength},
      {-params.observed_range_behind - 0.5 * kUnseenLength, safe_speed + params.unseen_closing_speed, kUnseenLength}}};

  // The ego lane's cells cost the same for either side: evaluate them once per direction.
  thread_local std::array<std::vector<CellCost>, 2> ego_lane_costs;  // [0] forward, [1] rearward
  {
    DirectionInput in;
    in.map = &map;
    in.params = &params;
    in.context = &context;
    in.ego_lane = m >= 0 ? &by_lane[m] : &kNone;
    in.target_lane = &kNone;
    in.ego_speed = ego_speed;
    in.disabled = disabled_checks;
    for (int d = 0; d < 2; ++d) {
      in.direction = d == 0 ? 1 : -1;
      ego_lane_costs[d].resize(params.search_cells + 1);
      for (int j = 0; j <= params.search_cells; ++j) ego_lane_costs[d][j] = evaluate_cell(in, false, j);
    }
  }

  for (SidePlan& sp : plans) {
    const int target_lane = sp.side == Side::kLeft ? -1 : 1;
    sp.kind = context.merge_side && *context.merge_side == sp.side ? ManeuverKind::kMerge : ManeuverKind::kLaneChange;
    sp.lane_exists = m >= 1;
    sp.crossing_allowed = sp.lane_exists && (map.crossing_allowed(sp.side) || (disabled_checks & kCheckCrossing) != 0);
    const double target_end = sp.side == Side::kLeft ? context.left_lane_end : context.right_lane_end;  // [m]
    const double needed = safe_speed * (params.preparation_time + params.rss_lane_change_duration) +
                          params.observed_range_ahead;  // [m] the lane must go on at least this far
    const bool target_continues = !(target_end < needed) || (disabled_checks & kCheckLaneEnd) != 0;
    const bool usable = inputs_sane && sp.lane_exists && map.updated() && target_continues;
    DirectionInput in;
    in.map = &map;
    in.params = &params;
    in.context = &context;
    in.ego_lane = m >= 0 ? &by_lane[m] : &kNone;
    in.target_lane = sp.lane_exists ? &by_lane[target_lane + m] : &kNone;
    in.target_lane_index = target_lane;
    in.beyond_lane = sp.lane_exists && std::abs(2 * target_lane) <= m ? &by_lane[2 * target_lane + m] : nullptr;
    in.unseen = &unseen;
    in.ego_speed = ego_speed;
    in.disabled = disabled_checks;
    in.direction = 1;
    in.ego_lane_costs = &ego_lane_costs[0];
    // The cell beside the ego (j = 0, with its waits) does not depend on the direction.
    const CellCost beside = usable ? evaluate_target_beside(in) : CellCost{};
    sp.forward = plan_direction(in, usable, beside);
    in.direction = -1;
    in.ego_lane_costs = &ego_lane_costs[1];
    sp.rearward = plan_direction(in, usable, beside);
    // Eq. 7.6: no recommendation across a solid or undetected boundary, whatever the cost says.
    if (!sp.crossing_allowed) {
      sp.forward.valid = false;
      sp.rearward.valid = false;
    }
    const ManeuverPlan& better = sp.rearward.cost < sp.forward.cost ? sp.rearward : sp.forward;
    sp.best = to_recommendation(better, sp.side, sp.kind, usable && sp.crossing_allowed);
  }
  return plans;
}

const char* check_name(Check check) {
  switch (check) {
    case kCheckSpatialTarget: return "spatial_target";
    case kCheckSpatialTargetLag: return "spatial_target_lag";
    case kCheckSpatialEgo: return "spatial_ego";
    case kCheckPreparationLimit: return "preparation_limit";
    case kCheckEgoLaneGap: return "ego_lane_gap";
    case kCheckSafeDynamics: return "safe_dynamics";
    case kCheckRssTargetAhead: return "rss_target_ahead";
    case kCheckRssTargetBehind: return "rss_target_behind";
    case kCheckRssPassed: return "rss_passed";
    case kCheckLaneEntry: return "lane_entry";
    case kCheckRssLeader: return "rss_leader";
    case kCheckRssFollower: return "rss_follower";
    case kCheckRssBeyond: return "rss_beyond";
    case kCheckRssUnseen: return "rss_unseen";
    case kCheckCostLimit: return "cost_limit";
    case kCheckCrossing: return "crossing";
    case kCheckLaneEnd: return "lane_end";
  }
  return "unknown";
}

InvalidExplanation explain_invalid(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                   const ManeuverContext& context, Side side) {
  InvalidExplanation e;
  const int s = side == Side::kLeft ? 0 : 1;
  auto valid_without = [&](std::uint32_t disabled) {
    return plan_maneuvers(map, ego_speed, params, context, disabled)[s].best.valid;
  };
  if (valid_without(0u)) {
    e.valid = true;
    return e;
  }
  if (!(std::isfinite(ego_speed) && ego_speed >= 0.0) || !validate(params).ok()) {
    e.structural = "bad_input";
    return e;
  }
  if (!map.updated()) {
    e.structural = "map_not_updated";
    return e;
  }
  if (map.lanes_per_side() < 1) {
    e.structural = "no_lane";
    return e;
  }
  for (int i = 0; i < kCheckCount; ++i) {
    if (valid_without(1u << i)) e.single |= 1u << i;
  }
  if (e.single != 0) return e;
  for (int i = 0; i < kCheckCount; ++i) {
    for (int j = i + 1; j < kCheckCount; ++j) {
      const std::uint32_t pair = (1u << i) | (1u << j);
      if (valid_without(pair)) e.pairs.push_back(pair);
    }
  }
  e.needs_more = e.pairs.empty();
  return e;
}

std::string explanation_key(const InvalidExplanation& e) {
  if (e.valid) return "";
  if (!e.structural.empty()) return e.structural;
  auto names = [](std::uint32_t bits, const char* separator) {
    std::string out;
    for (int i = 0; i < kCheckCount; ++i) {
      if ((bits & (1u << i)) == 0) continue;
      if (!out.empty()) out += separator;
      out += check_name(static_cast<Check>(1u << i));
    }
    return out;
  };
  if (e.single != 0) return names(e.single, "|");
  if (e.needs_more) return "three_or_more";
  std::string out;
  for (std::uint32_t pair : e.pairs) {
    if (!out.empty()) out += "|";
    out += names(pair, "+");
  }
  return out;
}

std::vector<Recommendation> recommend(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                      const ManeuverContext& context) {
  const std::array<SidePlan, 2> plans = plan_maneuvers(map, ego_speed, params, context);
  return {plans[0].best, plans[1].best};
}

}  // namespace surround::lcm

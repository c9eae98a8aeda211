#include "surround/lcm_eval/manoeuvre.hpp"

#include "surround/lcm/cost_terms.hpp"

#include <algorithm>
#include <cmath>

namespace surround::lcm_eval {

double rss_min_safe_distance(double rear_speed, double front_speed, const RssParams& p) {
  // The recommender's own RSS rule (core/lcm), so judge and rule cannot drift apart.
  return lcm::rss_min_safe_distance(rear_speed, front_speed, p.response_time, p.max_acceleration, p.min_braking,
                                    p.max_braking);
}

double longitudinal_gap(const sim::Vehicle& a, const sim::Vehicle& b) {
  return std::abs(a.station - b.station) - 0.5 * (a.length + b.length);
}

Result<JudgeLanes> parse_judge_lanes(const std::string& text) {
  if (text == "index") return JudgeLanes::kIndex;
  if (text == "overlap") return JudgeLanes::kOverlap;
  return invalid_argument("judge_lanes: unknown value '" + text + "' (use index or overlap)");
}

const char* to_string(JudgeLanes lanes) { return lanes == JudgeLanes::kIndex ? "index" : "overlap"; }

bool in_lane(const sim::World& world, const sim::Vehicle& v, int lane, JudgeLanes rule) {
  if (rule == JudgeLanes::kIndex) return v.occupies(lane);
  if (lane < 0 || !world.road->lane_exists(lane, v.station)) return false;
  const double width = world.road->lane_width(lane, v.station);  // [m]
  if (!(width > 0.0)) return false;
  const double centre = world.road->lane_center(lane, v.station);  // [m]
  // Open intervals: a body touching the lane's edge is not in it.
  return v.lateral + 0.5 * v.width > centre - 0.5 * width && v.lateral - 0.5 * v.width < centre + 0.5 * width;
}

bool ego_collides(const sim::World& world) {
  const sim::Vehicle& ego = world.ego();
  for (std::size_t i = 1; i < world.vehicles.size(); ++i) {
    const sim::Vehicle& v = world.vehicles[i];
    if (longitudinal_gap(ego, v) < 0.0 && std::abs(ego.lateral - v.lateral) < 0.5 * (ego.width + v.width)) return true;
  }
  return false;
}

namespace {

// gap - d_min to the nearest-in-RSS-terms vehicle in `lane` (and, with `extra`, the vehicles with
// those ids wherever they are); +inf with none.
double rss_margin(const sim::World& world, int lane, const RssParams& rss, JudgeLanes rule, int* worst = nullptr,
                  const std::vector<std::int32_t>* extra = nullptr) {
  const sim::Vehicle& ego = world.ego();
  double margin = 1e9;
  for (std::size_t i = 1; i < world.vehicles.size(); ++i) {
    const sim::Vehicle& v = world.vehicles[i];
    const bool listed = extra && std::find(extra->begin(), extra->end(), v.id) != extra->end();
    if (!listed && !in_lane(world, v, lane, rule)) continue;
    const bool ahead = v.station >= ego.station;
    const double d_min = ahead ? rss_min_safe_distance(ego.speed, v.speed, rss) : rss_min_safe_distance(v.speed, ego.speed, rss);
    const double m = longitudinal_gap(ego, v) - d_min;
    if (m < margin) {
      margin = m;
      if (worst) *worst = v.id;
    }
  }
  return margin;
}

}  // namespace

std::vector<std::int32_t> ego_lane_neighbours(const sim::World& world, JudgeLanes rule) {
  const sim::Vehicle& ego = world.ego();
  const sim::Vehicle* ahead = nullptr;
  const sim::Vehicle* behind = nullptr;
  for (std::size_t i = 1; i < world.vehicles.size(); ++i) {
    const sim::Vehicle& v = world.vehicles[i];
    if (!in_lane(world, v, ego.lane, rule)) continue;
    if (v.station >= ego.station) {
      if (!ahead || v.station < ahead->station) ahead = &v;
    } else if (!behind || v.station > behind->station) {
      behind = &v;
    }
  }
  std::vector<std::int32_t> ids;
  if (ahead) ids.push_back(ahead->id);
  if (behind) ids.push_back(behind->id);
  return ids;
}

ManoeuvreOutcome execute_lane_change(sim::Simulator& sim, Side side, const SafetyParams& params, bool collision_so_far,
                                     const std::vector<std::int32_t>& also_in_target) {
  ManoeuvreOutcome out;
  out.collision = collision_so_far;
  const int direction = side == Side::kLeft ? -1 : +1;
  const sim::Vehicle& ego_now = sim.world().ego();
  const int target = ego_now.lane + direction;
  const int boundary = direction < 0 ? ego_now.lane : ego_now.lane + 1;
  out.legal = sim.world().road->crossable(boundary, ego_now.station);
  sim.set_ego_override(sim::EgoCommand{std::nullopt, direction < 0 ? sim::LaneChangeRequest::kLeft
                                                                   : sim::LaneChangeRequest::kRight});
  sim.step();
  if (!sim.world().ego().lane_change || sim.world().ego().lane != target) return out;  // refused: no such lane
  out.executed = true;
  const int max_steps = static_cast<int>(std::ceil(params.max_change_time / sim.config().step));
  for (int k = 0; k <= max_steps; ++k) {
    const sim::World& w = sim.world();
    if (ego_collides(w)) out.collision = true;
    int worst = -1;
    const double margin = rss_margin(w, target, params.rss, params.lanes, &worst);
    if (margin < out.min_rss_margin) {
      out.min_rss_margin = margin;
      out.worst_vehicle = worst;
      out.worst_time = (k + 1) * sim.config().step;
    }
    if (margin < 0.0) out.rss_violation = true;
    if (out.rss_violation || (!also_in_target.empty() && rss_margin(w, target, params.rss, params.lanes, nullptr, &also_in_target) < 0.0)) {
      out.robust_rss_violation = true;
    }
    if (out.unsafe() || !w.ego().lane_change) break;  // verdict reached, or the change is complete
    sim.step();
  }
  return out;
}

ManoeuvreOutcome execute_manoeuvre(sim::Simulator& sim, const Manoeuvre& m, const SafetyParams& params,
                                   const std::vector<std::int32_t>& also_in_target) {
  sim.set_ego_override(sim::EgoCommand{m.acceleration, sim::LaneChangeRequest::kNone});
  const int steps = static_cast<int>(std::lround(m.timing / sim.config().step));
  bool collision = false;
  for (int k = 0; k < steps && !collision; ++k) {
    sim.step();
    collision = ego_collides(sim.world());
  }
  if (collision) {
    ManoeuvreOutcome out;
    out.collision = true;
    out.executed = true;
    return out;
  }
  return execute_lane_change(sim, m.side, params, false, also_in_target);
}

}  // namespace surround::lcm_eval

// Ground-truth checks of one lane change in a forked simulator, and the RSS distance they use.
//
//   sim::Simulator fork = sim;  // value semantics
//   ManoeuvreOutcome o = execute_manoeuvre(fork, {Side::kLeft, 1.0, 2.0}, SafetyParams{});
//   if (o.unsafe()) ...
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/sim/simulator.hpp"

namespace surround::lcm_eval {

// Responsibility-Sensitive Safety (Shalev-Shwartz et al. 2017), longitudinal part.
struct RssParams {
  double response_time = 1.0;     // rho [s]
  double max_acceleration = 3.5;  // a_max,accel [m/s^2] of the rear vehicle during rho
  double min_braking = 4.0;       // a_min,brake [m/s^2] the rear vehicle is sure to manage
  double max_braking = 8.0;       // a_max,brake [m/s^2] the front vehicle might brake with
};

// RSS Definition 1: d_min = [v_r rho + a_max rho^2 / 2 + (v_r + rho a_max)^2 / (2 b_min)
//                            - v_f^2 / (2 b_max)]_+   with speeds [m/s] >= 0, result [m].
// Delegates to surround::lcm::rss_min_safe_distance, the recommender's feasibility rule.
double rss_min_safe_distance(double rear_speed, double front_speed, const RssParams& params);

// Which vehicles the judge (and the oracle and baselines) count "in" a lane at a time step.
//   kIndex:   Vehicle::occupies(lane): its lane index, and its origin lane mid-change. The
//             simulator switches the index in one step at the decision, before any lateral motion,
//             so a vehicle counts in its target lane while its body is still wholly in its old one.
//   kOverlap: its body (true lateral position +- half its true width, on the road's lateral
//             coordinate) overlaps the lane's extent (lane_center +- lane_width / 2 at its
//             station); a lane absent or of zero width there holds nobody. The literal reading of
//             "a vehicle in the target lane" (RSS's longitudinal rule is for laterally
//             overlapping vehicles). Heading is ignored (the body is taken along the road).
enum class JudgeLanes { kIndex, kOverlap };

// "index" / "overlap"; anything else: an error naming the value and the allowed ones.
Result<JudgeLanes> parse_judge_lanes(const std::string& text);
const char* to_string(JudgeLanes lanes);

struct SafetyParams {
  RssParams rss;
  double max_change_time = 8.0;  // [s] the lane change is followed at most this long after it starts
  JudgeLanes lanes = JudgeLanes::kOverlap;  // lane membership of the other vehicles (see JudgeLanes)
};

// Whether `v` is in `lane` at this step under `rule` (see JudgeLanes).
bool in_lane(const sim::World& world, const sim::Vehicle& v, int lane, JudgeLanes rule);

// Accelerate at `acceleration` for `timing`, then command the lane change (the simulator runs its
// 4-6 s quintic profile under the ego's IDM).
struct Manoeuvre {
  Side side = Side::kLeft;
  double acceleration = 0.0;  // [m/s^2]
  double timing = 0.0;        // [s]
};

struct ManoeuvreOutcome {
  bool executed = false;       // the lane change started (the target lane existed)
  bool legal = false;          // the boundary was crossable (Eq. 7.6) where the change started
  bool collision = false;      // the ego's box overlapped another vehicle's at some step
  bool rss_violation = false;  // a target-lane gap fell below rss_min_safe_distance during the change
  double min_rss_margin = 1e9; // [m] min over the change of gap - d_min (negative = violation)
  int worst_vehicle = -1;      // sim id of the vehicle that gave min_rss_margin (-1: none)
  double worst_time = 0.0;     // [s] after the change was commanded
  // The fairer oracle's question: with the vehicles of `also_in_target` (the ego lane's leader and
  // follower at the decision, which may change with the ego) judged as target-lane vehicles too, a
  // gap fell below rss_min_safe_distance. Implies nothing about rss_violation (those are judged as usual).
  bool robust_rss_violation = false;
  bool unsafe() const { return collision || rss_violation; }
  bool safe() const { return executed && !unsafe(); }
  bool robust_safe() const { return safe() && !robust_rss_violation; }
};

// Runs the manoeuvre on `sim` (modified; pass a copy) and judges it on ground truth. Requires the
// ego not to be mid lane change.
// `also_in_target`: sim ids of vehicles also RSS-judged as if in the target lane, for
// robust_rss_violation (empty: robust_rss_violation = rss_violation's RSS part only).
ManoeuvreOutcome execute_manoeuvre(sim::Simulator& sim, const Manoeuvre& manoeuvre, const SafetyParams& params,
                                   const std::vector<std::int32_t>& also_in_target = {});

// The second half only: command the lane change now and follow it. `collision_so_far` carries the
// preparation's result.
ManoeuvreOutcome execute_lane_change(sim::Simulator& sim, Side side, const SafetyParams& params,
                                     bool collision_so_far = false,
                                     const std::vector<std::int32_t>& also_in_target = {});

// The ego lane's nearest vehicles ahead and behind (ground truth, sim ids; none: absent), the ones
// the robust judgement treats as possibly changing with the ego.
std::vector<std::int32_t> ego_lane_neighbours(const sim::World& world, JudgeLanes rule = JudgeLanes::kOverlap);

// Whether the ego's box overlaps any other vehicle's (road coordinates).
bool ego_collides(const sim::World& world);

// Bumper-to-bumper longitudinal gap [m] between two vehicles (negative = overlapping along the road).
double longitudinal_gap(const sim::Vehicle& a, const sim::Vehicle& b);

}  // namespace surround::lcm_eval

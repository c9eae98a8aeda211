// Lane change and merge recommendations by dynamic programming over the drivability map
// (the seed's Sec. 7.4, Algorithm 2).
//
//   auto params = surround::lcm::load_lcm_params(cfg->section("lcm"));
//   result.recommendations = surround::lcm::recommend(map, ego_speed, *params);  // left, right
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <optional>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/dpdm/drivability_map.hpp"
#include "surround/lcm/lcm_params.hpp"
#include "surround/lcm/track_accelerations.hpp"

namespace surround::lcm {

// What the map cannot know: a merge (the ego's lane ends, e.g. an on-ramp).
struct ManeuverContext {
  std::optional<Side> merge_side;  // the side to merge to; that side's recommendation is a kMerge
  double ego_lane_end = std::numeric_limits<double>::infinity();  // [m] z where the ego lane ends
  // [m] z where the lane on the left / right ends (an on-ramp's taper). A side whose lane ends
  // before the ego could finish the change and drive on (preparation_time + rss_lane_change_duration
  // at the ego's speed, plus observed_range_ahead) gets no recommendation.
  double left_lane_end = std::numeric_limits<double>::infinity();
  double right_lane_end = std::numeric_limits<double>::infinity();
  // [m/s] the speed the ego's driver (or ACC) returns to, for LcmParams::rss_ego_idm; NaN: unknown,
  // the ego's speed is used.
  double ego_cruise_speed = std::numeric_limits<double>::quiet_NaN();
  // The tracks' estimated accelerations, for LcmParams::rss_track_acceleration (null: none; the
  // caller feeds it the same tracks as the map, every update).
  const TrackAccelerations* track_accelerations = nullptr;
};

// The cost of one DP cell (i = ego or target lane, j = cells ahead or behind), Algorithm 2's body.
struct CellCost {
  bool available = false;          // the cell exists in the map
  bool feasible = true;            // false: infeasible_cost replaced the dynamics cost
  double spatial = 0.0;            // Eq. 7.9
  double distance = 0.0;           // Eq. 7.11
  double dynamics = 0.0;           // Eq. 7.12 (sum over pertinent vehicles) or infeasible_cost
  double local = 0.0;              // spatial + distance + dynamics
  double preparation_acceleration = 0.0;  // [m/s^2] a_j of Eq. 7.10
  double preparation_time = 0.0;          // [s] t of Eq. 7.10 (0 for the cell beside the ego)
  double safe_acceleration = 0.0;         // [m/s^2] a_safe of the dominant pertinent vehicle
  double safe_time = 0.0;                 // [s] t_safe of it
  bool rss_rejected = false;              // infeasible by the RSS check alone (every earlier one passed)
};

struct PathCell {
  int lane = 0;  // relative to the ego lane
  int row = 0;   // map row
};

// The min-cost manoeuvre into one side's adjacent lane in one direction (forward or rearward).
struct ManeuverPlan {
  bool valid = false;          // crossing allowed, the lane exists and cost <= max_valid_cost
  double cost = std::numeric_limits<double>::infinity();
  double acceleration = 0.0;   // [m/s^2] a_j + a_safe of the target cell
  double timing = 0.0;         // [s] max(t_j, t_safe): apply `acceleration` this long, then change lanes
  int target_row = -1;         // map row of the target cell
  int target_offset = 0;       // cells from the ego's row, signed (forward positive)
  std::vector<PathCell> path;  // from the ego's cell to the target cell
  // The DP table, [i][j], i = 0 ego lane, 1 target lane; j = 0 .. search_cells.
  std::array<std::vector<CellCost>, 2> cells;
  std::array<std::vector<double>, 2> cumulative;  // cost(i, j)
  std::vector<bool> switched_at;  // [j]: cost(1, j) came from switching lanes at j (B), not staying (A)
  int target_lane = 0;            // -1 left, +1 right
  int ego_row = 0;                // map row of the ego
  int direction = 1;              // +1 forward, -1 rearward

  // The min-cost path from the ego's cell to target-lane cell j (0 .. search_cells) of the table.
  std::vector<PathCell> path_to(int j) const;
};

struct SidePlan {
  Side side = Side::kLeft;
  ManeuverKind kind = ManeuverKind::kLaneChange;
  bool lane_exists = false;        // the map has a lane on this side
  bool crossing_allowed = false;   // Eq. 7.6 for the boundary to cross, now
  ManeuverPlan forward;
  ManeuverPlan rearward;
  Recommendation best;             // the cheaper of the two (forward on ties)
};

// Algorithm 2 for both sides, forward and rearward, on the map's last update. ego_speed [m/s]
// (normally map.ego_speed()). Vehicles come from map.objects() with the lane the map gave them.
// A side is invalid while the boundary to cross is solid or undetected (Eq. 7.6), whatever the cost.
std::array<SidePlan, 2> plan_maneuvers(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                       const ManeuverContext& context = {});

// The recommender's checks that can make a side invalid, as bit flags. plan_maneuvers can leave
// any of them out (`disabled_checks`), which is how explain_invalid attributes an invalid side to
// the checks that made it so (surround-eval-lcm --explain-misses). 0 = every check, the normal plan.
enum Check : std::uint32_t {
  kCheckSpatialTarget = 1u << 0,     // Eq. 7.9 on target-lane cells: P(D) taken as 1
  kCheckSpatialTargetLag = 1u << 1,  // ... only where this update's evidence says free (not occupied,
                                     //     lane passable): the Markov filter's memory (Eq. 7.8)
  kCheckSpatialEgo = 1u << 2,        // Eq. 7.9 on ego-lane cells (the merge's lane end still counts)
  kCheckPreparationLimit = 1u << 3,  // |a_j| of Eq. 7.10 <= max_acceleration
  kCheckEgoLaneGap = 1u << 4,        // keeps_gap_while_preparing to the ego lane's vehicles
  kCheckSafeDynamics = 1u << 5,      // Eq. 7.12's infeasibility (gap, headway, max_acceleration, squeeze)
  kCheckRssTargetAhead = 1u << 6,    // RSS against the target lane's vehicles (tracked there by centre)
                                     //     ahead of the ego when the change starts
  kCheckRssPassed = 1u << 7,         // rss_passed_accel for the ones passed while preparing (off: rss_other_accel)
  kCheckLaneEntry = 1u << 8,         // vehicles counted in a neighbouring lane by lane_entry_* (off: their own lane only)
  kCheckRssLeader = 1u << 9,         // rss_leader_may_change
  kCheckRssFollower = 1u << 10,      // rss_follower_may_pass
  kCheckRssBeyond = 1u << 11,        // rss_beyond_lane_may_enter
  kCheckRssUnseen = 1u << 12,        // the unseen vehicle at the sensors' reach
  kCheckCostLimit = 1u << 13,        // max_valid_cost (off: valid unless an infeasible cell is on the path)
  kCheckCrossing = 1u << 14,         // Eq. 7.6, the boundary is crossable now
  kCheckLaneEnd = 1u << 15,          // the target lane goes on long enough (ManeuverContext::*_lane_end)
  kCheckRssTargetBehind = 1u << 16,  // ... and behind it when the change starts (also the passed ones)
};
constexpr int kCheckCount = 17;
// "spatial_target", "rss_leader", ...: the check's name in surround-eval-lcm's JSON.
const char* check_name(Check check);

std::array<SidePlan, 2> plan_maneuvers(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                       const ManeuverContext& context, std::uint32_t disabled_checks);

// Why one side is invalid, by counterfactual: which checks, left out, make it valid.
struct InvalidExplanation {
  bool valid = false;           // the side is valid: nothing to explain
  // Set when no check can be left out to help: "no_lane" (the map has no lane there),
  // "map_not_updated", "bad_input" (ego speed or params).
  std::string structural;
  std::uint32_t single = 0;     // every check that alone, left out, makes the side valid
  // When no single one does: every pair (bit pair) that does, in the order of the Check bits.
  std::vector<std::uint32_t> pairs;
  bool needs_more = false;      // no single check and no pair does
};

// Plans with every check, then (if `side` is invalid) once per check left out, then per pair.
// Costs up to 1 + 17 + 136 plans: for diagnostics, not for the 10 Hz loop.
InvalidExplanation explain_invalid(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                   const ManeuverContext& context, Side side);

// One key per explanation, partitioning invalid sides: the structural cause; else the names of the
// single checks joined by '|' (e.g. "rss_leader" or "rss_leader|rss_target_ahead"); else the pairs
// joined by '|', each "a+b"; else "three_or_more"; "" for a valid side.
std::string explanation_key(const InvalidExplanation& explanation);

// The best recommendation per side: {left, right}.
std::vector<Recommendation> recommend(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                      const ManeuverContext& context = {});

}  // namespace surround::lcm

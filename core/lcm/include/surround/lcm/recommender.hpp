// Lane change and merge recommendations by dynamic programming over the drivability map
// (the seed's Sec. 7.4, Algorithm 2).
//
//   auto params = surround::lcm::load_lcm_params(cfg->section("lcm"));
//   result.recommendations = surround::lcm::recommend(map, ego_speed, *params);  // left, right
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/dpdm/drivability_map.hpp"
#include "surround/lcm/lcm_params.hpp"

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

// The best recommendation per side: {left, right}.
std::vector<Recommendation> recommend(const dpdm::DrivabilityMap& map, double ego_speed, const LcmParams& params,
                                      const ManeuverContext& context = {});

}  // namespace surround::lcm

// The Dynamic Probabilistic Drivability Map (the seed's Sec. 7.3): convex quadrilateral cells that
// follow the lanes, each with P(D) filtered over time and the objects inside it (Table 7.1).
//
//   auto params = surround::dpdm::load_dpdm_params(cfg->section("dpdm"));
//   auto map = surround::dpdm::DrivabilityMap::create(*params);
//   SURROUND_RETURN_IF_ERROR(map->update(t, boundaries, tracks, ego_speed, ego_yaw_rate));
//   result.cells = map->cells();
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/dpdm/convex_quad.hpp"
#include "surround/dpdm/dpdm_params.hpp"
#include "surround/dpdm/lane_geometry.hpp"
#include "surround/dpdm/markov_chain.hpp"

namespace surround::dpdm {

// An object (partly) inside a cell, as Table 7.1 lists it, at the map's time.
struct Occupant {
  std::uint32_t track_id = 0;
  Eigen::Vector2d position{0, 0};  // [m] (x, z) of its centre
  Eigen::Vector2d velocity{0, 0};  // [m/s] (vx, vz) over ground, in the ego frame
  double width = 0.0;              // [m]
  double length = 0.0;             // [m]
  double heading = 0.0;            // [rad] CCW positive
  double yaw_rate = 0.0;           // [rad/s] CCW positive
};

// One cell with everything Table 7.1 lists, plus this update's evidence.
struct MapCell {
  int row = 0;                     // 0 = rearmost
  int lane = 0;                    // relative to the ego lane, negative left
  ConvexQuad quad;                 // corners p1..p4 and lines l1..l4 [m]
  double probability_drivable = 0.5;       // P(D), Eq. 7.5 filtered with Eq. 7.8
  double probability_given_vehicles = 0.5; // P(D | V) of this update (Eq. 7.5)
  double probability_given_lanes = 0.5;    // P(D | L) of this update (Eq. 7.5)
  bool occupied = false;                   // Eq. 7.7: V = 0 this update
  bool lane_passable = true;               // Eq. 7.6: L = 1 (every boundary between it and the ego lane)
  std::vector<Occupant> occupants;
};

// An input object with what the map derived from it.
struct MapObject {
  TrackedObject object;     // as given, at the update's time
  TrackedObject predicted;  // Eq. 7.3 delta-t = prediction_horizon ahead, in the ego frame then (Eq. 7.4)
  int lane = kLaneUnknown;  // the lane of its centre in the map geometry (also beyond the rows)
};

class DrivabilityMap {
 public:
  // Fails (naming the field) when the params do not validate.
  static Result<DrivabilityMap> create(const DpdmParams& params);

  // One map update at time t [ns]: lane geometry from `boundaries` (at most one per position),
  // occupancy from `objects` (TrackedObject, ego frame at t), ego motion from CAN speed [m/s] and
  // yaw rate [rad/s, left positive]. Rejects, leaving the map unchanged: t before the previous
  // update (OUT_OF_RANGE); non-finite values, a duplicate boundary position, |heading| >= 1.5 rad,
  // a non-positive or > 50 m object size, ego speed outside [0, 100] m/s or |yaw rate| > 3 rad/s
  // (INVALID_ARGUMENT, naming the field).
  Status update(TimestampNs t, const std::vector<LaneBoundary>& boundaries, const std::vector<TrackedObject>& objects,
                double ego_speed, double ego_yaw_rate);
  // Forgets the history: every P(D) back to initial_probability, no objects.
  void reset();

  // The cells as the pipeline's result carries them, row-major (index row * lanes + lane + m).
  const std::vector<DrivabilityCell>& cells() const { return exported_; }
  // The full cells (Table 7.1), same order.
  const std::vector<MapCell>& map_cells() const { return cells_; }
  bool has_cell(int row, int lane) const {
    return row >= 0 && row < params_.rows && lane >= -lanes_per_side() && lane <= lanes_per_side();
  }
  // Requires has_cell(row, lane).
  const MapCell& cell(int row, int lane) const { return cells_[cell_index(row, lane)]; }
  int cell_index(int row, int lane) const { return row * params_.lanes + lane + lanes_per_side(); }

  // The cell containing point p [m] (x, z), found by an O(1) hash (row from z, lane from x across
  // the row's width) and confirmed or walked to its neighbour with Algorithm 1; nullopt outside.
  // A point on an edge shared by two cells gets one of them.
  std::optional<int> locate(const Eigen::Vector2d& p) const;
  // The lane whose boundaries enclose (x, z) [m], also beyond the rows; kLaneUnknown outside them.
  int lane_at(double x, double z) const;

  int rows() const { return params_.rows; }
  int lanes() const { return params_.lanes; }
  int lanes_per_side() const { return (params_.lanes - 1) / 2; }
  // The row of the ego vehicle: the one spanning z in [0, cell_length).
  int ego_row() const { return params_.rows_behind; }
  double cell_length() const { return params_.cell_length; }  // [m]
  double row_start_z(int row) const { return (row - params_.rows_behind) * params_.cell_length; }  // [m]

  const LaneGeometry& geometry() const { return geometry_; }
  // Eq. 7.6 for the boundary between the ego lane and the adjacent lane on `side`.
  bool crossing_allowed(Side side) const { return geometry_.passable(side == Side::kLeft ? 0 : 1); }
  const std::vector<MapObject>& objects() const { return objects_; }
  const DpdmParams& params() const { return params_; }
  const DrivabilityMarkovChain& chain() const { return chain_; }
  bool updated() const { return last_update_.has_value(); }
  std::optional<TimestampNs> last_update() const { return last_update_; }
  double ego_speed() const { return ego_speed_; }        // [m/s] of the last update
  double ego_yaw_rate() const { return ego_yaw_rate_; }  // [rad/s] of the last update

 private:
  explicit DrivabilityMap(const DpdmParams& params);
  void rebuild_geometry();
  void mark_point(const Eigen::Vector2d& p, int object_index, const TrackedObject& as_occupant);
  void mark_object(int object_index);
  void export_cells();

  // Per row, for the O(1) lane guess of locate(): x of the leftmost boundary at the row's rear
  // edge, its slope dx/dz in the row, and 1 / the row's mean lane width.
  struct RowHash {
    double rear_z = 0.0;          // [m] row_start_z of the row
    double left_x = 0.0;          // [m]
    double left_slope = 0.0;      // [m/m]
    double inverse_width = 0.0;   // [1/m]
  };

  DpdmParams params_;
  DrivabilityMarkovChain chain_;
  BinaryObservationModel vehicle_model_;
  BinaryObservationModel lane_model_;
  LaneGeometry geometry_;
  std::vector<double> row_edge_x_;  // [m] (rows + 1) x (lanes + 1): boundary slot x at each row edge z
  std::vector<RowHash> row_hash_;
  double inverse_cell_length_ = 0.2;  // [1/m]
  double z_min_ = 0.0;                // [m] row_start_z(0), the rear edge of the map
  double z_max_ = 0.0;                // [m] row_start_z(rows), its front edge
  int lanes_per_side_ = 0;            // lanes_per_side(), cached for locate()
  double ego_heading_change_ = 0.0;      // [rad] of the ego over prediction_horizon, this update
  double ego_heading_change_cos_ = 1.0;  // cos of it
  double ego_heading_change_sin_ = 0.0;  // sin of it
  std::vector<MapCell> cells_;
  std::vector<int> last_marked_by_;  // per cell: the object that last added itself as occupant
  std::vector<MapObject> objects_;
  std::vector<DrivabilityCell> exported_;
  // What the geometry was last built from: the boundaries as given and the path curvature
  // LaneGeometry::build uses without them. The same inputs give the same cells, so an update whose
  // lanes did not change keeps them.
  bool geometry_built_ = false;
  std::vector<LaneBoundary> geometry_boundaries_;
  double geometry_path_curvature_ = 0.0;  // [1/m]
  std::optional<TimestampNs> last_update_;
  double ego_speed_ = 0.0;     // [m/s]
  double ego_yaw_rate_ = 0.0;  // [rad/s]
};

}  // namespace surround::dpdm

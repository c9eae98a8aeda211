#include "surround/dpdm/drivability_map.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "surround/ego/ego_motion.hpp"

namespace surround::dpdm {

namespace {

constexpr double kMaxEgoSpeed = 100.0;        // [m/s] as core/ego's CAN gate
constexpr double kMaxEgoYawRate = 3.0;        // [rad/s] as core/ego's CAN gate
constexpr double kMaxBoundaryHeading = 1.5;   // [rad] tan(psi) of Eq. 7.1 explodes toward pi/2
constexpr double kMaxObjectExtent = 50.0;     // [m] width or length

bool finite(double v) { return std::isfinite(v); }

// floor() for the hash, without the libm call that std::floor compiles to without SSE 4.1; v is
// finite and well inside the int range here.
int floor_to_int(double v) {
  const int i = static_cast<int>(v);
  return v < i ? i - 1 : i;
}
bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

Status check_inputs(const std::vector<LaneBoundary>& boundaries, const std::vector<TrackedObject>& objects,
                    double ego_speed, double ego_yaw_rate) {
  if (!finite(ego_speed) || ego_speed < 0.0 || ego_speed > kMaxEgoSpeed) {
    return invalid_argument("ego_speed = " + std::to_string(ego_speed) + " m/s must lie in [0, 100]");
  }
  if (!finite(ego_yaw_rate) || std::abs(ego_yaw_rate) > kMaxEgoYawRate) {
    return invalid_argument("ego_yaw_rate = " + std::to_string(ego_yaw_rate) + " rad/s must lie in [-3, 3]");
  }
  bool seen[4] = {false, false, false, false};
  for (std::size_t i = 0; i < boundaries.size(); ++i) {
    const LaneBoundary& b = boundaries[i];
    auto name = [i] { return "boundaries[" + std::to_string(i) + "]"; };
    if (!finite(b.lateral_offset) || !finite(b.heading) || !finite(b.curvature) || !finite(b.curvature_rate)) {
      return invalid_argument(name() + " has a non-finite coefficient");
    }
    if (std::abs(b.heading) >= kMaxBoundaryHeading) {
      return invalid_argument(name() + ".heading = " + std::to_string(b.heading) + " rad must be below 1.5 in size");
    }
    const int slot = boundary_index(b.position) + 1;
    if (slot < 0 || slot > 3) return invalid_argument(name() + ".position is not a known BoundaryPosition");
    if (seen[slot]) return invalid_argument(name() + ".position repeats an earlier boundary's position");
    seen[slot] = true;
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const TrackedObject& o = objects[i];
    auto name = [i] { return "objects[" + std::to_string(i) + "]"; };
    if (!finite(o.position)) return invalid_argument(name() + ".position is not finite");
    if (!finite(o.velocity)) return invalid_argument(name() + ".velocity is not finite");
    if (!finite(o.heading) || !finite(o.yaw_rate)) return invalid_argument(name() + ".heading/yaw_rate is not finite");
    if (!(o.width > 0.0 && o.width <= kMaxObjectExtent) || !(o.length > 0.0 && o.length <= kMaxObjectExtent)) {
      return invalid_argument(name() + " width/length must lie in (0, 50] m");
    }
    if (!o.covariance.allFinite()) return invalid_argument(name() + ".covariance is not finite");
  }
  return Status::ok_status();
}

// Eq. 7.3 with the linearized constant-velocity model over (X, dX, Z, dZ, W, L, psi, dpsi), then
// the ego's own motion over the same dt (Eq. 7.4) into the ego frame at t + dt:
// p' = R (p + v dt - t_ego), v' = R v, R = R(-rotation) (as ego::transform_point / transform_vector,
// with R computed once per update).
TrackedObject predict_object(const TrackedObject& o, double dt, double accel_sigma, const ego::EgoDelta& ego,
                             const Eigen::Matrix2d& R) {
  TrackedObject p = o;
  if (dt <= 0.0) return p;
  p.position = R * (o.position + o.velocity * dt - ego.translation);
  p.velocity = R * o.velocity;
  p.heading = o.heading + o.yaw_rate * dt - ego.rotation;
  // Sigma' = J (A Sigma A^T + Q) J^T over (x, vx, z, vz), A = I + dt (e0 e1^T + e2 e3^T), Q from
  // white acceleration; J applies R to the (x, z) and (vx, vz) pairs. Done by rows and columns.
  Eigen::Matrix4d M = o.covariance;
  M.row(0) += dt * M.row(1);
  M.row(2) += dt * M.row(3);
  M.col(0) += dt * M.col(1);
  M.col(2) += dt * M.col(3);
  const double q = accel_sigma * accel_sigma;
  const double q_pp = q * dt * dt * dt * dt / 4.0, q_pv = q * dt * dt * dt / 2.0, q_vv = q * dt * dt;
  for (int axis = 0; axis < 4; axis += 2) {
    M(axis, axis) += q_pp;
    M(axis, axis + 1) += q_pv;
    M(axis + 1, axis) += q_pv;
    M(axis + 1, axis + 1) += q_vv;
  }
  if (ego.rotation != 0.0) {
    for (int v = 0; v < 2; ++v) {  // rows: (v, v + 2) is the (x, z) pair of positions or velocities
      const Eigen::RowVector4d a = M.row(v), b = M.row(v + 2);
      M.row(v) = R(0, 0) * a + R(0, 1) * b;
      M.row(v + 2) = R(1, 0) * a + R(1, 1) * b;
    }
    for (int v = 0; v < 2; ++v) {  // columns likewise
      const Eigen::Vector4d a = M.col(v), b = M.col(v + 2);
      M.col(v) = R(0, 0) * a + R(0, 1) * b;
      M.col(v + 2) = R(1, 0) * a + R(1, 1) * b;
    }
  }
  p.covariance = M;
  p.time_since_update = o.time_since_update + dt;
  return p;
}

// The only use LaneGeometry::build makes of the ego speed and yaw rate (its lanes without boundaries).
double path_curvature_of(double ego_speed, double ego_yaw_rate, const DpdmParams& params) {
  return ego_speed >= params.min_speed_for_path_curvature ? -ego_yaw_rate / ego_speed : 0.0;
}

bool same_boundary(const LaneBoundary& a, const LaneBoundary& b) {
  return a.position == b.position && a.lateral_offset == b.lateral_offset && a.heading == b.heading &&
         a.curvature == b.curvature && a.curvature_rate == b.curvature_rate && a.marking == b.marking &&
         a.confidence == b.confidence;
}

bool same_boundaries(const std::vector<LaneBoundary>& a, const std::vector<LaneBoundary>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_boundary(a[i], b[i])) return false;
  }
  return true;
}

Occupant to_occupant(const TrackedObject& o) {
  return Occupant{o.track_id, o.position, o.velocity, o.width, o.length, o.heading, o.yaw_rate};
}

}  // namespace

Result<DrivabilityMap> DrivabilityMap::create(const DpdmParams& params) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  return DrivabilityMap(params);
}

DrivabilityMap::DrivabilityMap(const DpdmParams& params)
    : params_(params),
      chain_(params.p_drivable_given_drivable, params.p_drivable_given_blocked, params.transition_period),
      vehicle_model_{params.p_vehicle_free_given_drivable, params.p_vehicle_free_given_blocked},
      lane_model_{params.p_lane_pass_given_drivable, params.p_lane_pass_given_blocked} {
  const int n = params_.rows * params_.lanes;
  cells_.resize(n);
  exported_.resize(n);
  last_marked_by_.assign(n, -1);
  row_edge_x_.resize(static_cast<std::size_t>(params_.rows + 1) * (params_.lanes + 1));
  row_hash_.resize(params_.rows);
  inverse_cell_length_ = 1.0 / params_.cell_length;
  z_min_ = row_start_z(0);
  z_max_ = row_start_z(params_.rows);
  lanes_per_side_ = lanes_per_side();
  for (int r = 0; r < params_.rows; ++r) {
    for (int l = -lanes_per_side(); l <= lanes_per_side(); ++l) {
      MapCell& c = cells_[cell_index(r, l)];
      c.row = r;
      c.lane = l;
    }
  }
  geometry_ = LaneGeometry::build({}, params_, 0.0, 0.0);
  rebuild_geometry();
  reset();
}

void DrivabilityMap::reset() {
  for (MapCell& c : cells_) {
    c.probability_drivable = params_.initial_probability;
    c.probability_given_vehicles = params_.initial_probability;
    c.probability_given_lanes = params_.initial_probability;
    c.occupied = false;
    c.occupants.clear();
  }
  objects_.clear();
  last_update_.reset();
  export_cells();
}

void DrivabilityMap::rebuild_geometry() {
  const int slots = params_.lanes + 1;
  for (int e = 0; e <= params_.rows; ++e) {
    geometry_.boundaries_x(row_start_z(e), &row_edge_x_[static_cast<std::size_t>(e) * slots]);
  }
  const int m = lanes_per_side();
  std::array<EdgeLine, kMaxBoundaries> lateral;  // per slot, rear to front: inside toward -x
  for (int r = 0; r < params_.rows; ++r) {
    const double z0 = row_start_z(r), z1 = row_start_z(r + 1);
    const double* rear = &row_edge_x_[static_cast<std::size_t>(r) * slots];
    const double* front = rear + slots;
    for (int s = 0; s < slots; ++s) lateral[s] = edge_line_through({rear[s], z0}, {front[s], z1});
    RowHash& hash = row_hash_[r];
    hash.rear_z = z0;
    hash.left_x = rear[0];
    hash.left_slope = (front[0] - rear[0]) * inverse_cell_length_;
    hash.inverse_width = 2.0 * params_.lanes / ((rear[slots - 1] - rear[0]) + (front[slots - 1] - front[0]));
    for (int l = -m; l <= m; ++l) {
      const int s = l + m;  // slot of the lane's left boundary
      MapCell& c = cells_[cell_index(r, l)];
      // Corners counter-clockwise from rear-left; each line from its corner to the next. The
      // lateral lines are shared with the neighbours (flipped), the rear and front ones exact.
      c.quad.corners = {Eigen::Vector2d(rear[s], z0), Eigen::Vector2d(rear[s + 1], z0),
                        Eigen::Vector2d(front[s + 1], z1), Eigen::Vector2d(front[s], z1)};
      c.quad.lines = {EdgeLine{0.0, 1.0, -z0}, lateral[s + 1], EdgeLine{0.0, -1.0, z1}, lateral[s].flipped()};
      // Eq. 7.6 over every boundary between the ego lane and this one.
      bool passable = true;
      for (int k = 1; k <= l; ++k) passable = passable && geometry_.passable(k);
      for (int k = 0; k >= l + 1; --k) passable = passable && geometry_.passable(k);
      c.lane_passable = passable;
    }
  }
}

std::optional<int> DrivabilityMap::locate(const Eigen::Vector2d& p) const {
  const double z_min = z_min_, z_max = z_max_;
  if (!(p.y() >= z_min - kEdgeTolerance && p.y() <= z_max + kEdgeTolerance)) return std::nullopt;
  // Hash: the row from z (rows are slabs of constant z), the lane from x across the row's width.
  int row = std::clamp(floor_to_int((p.y() - z_min) * inverse_cell_length_), 0, params_.rows - 1);
  const RowHash& hash = row_hash_[row];
  const double across = (p.x() - (hash.left_x + hash.left_slope * (p.y() - hash.rear_z))) * hash.inverse_width;
  if (!(across >= -1.0 && across <= params_.lanes + 1.0)) return std::nullopt;  // clearly outside every lane
  const int m = lanes_per_side_;
  int lane = std::clamp(floor_to_int(across), 0, params_.lanes - 1) - m;
  // Algorithm 1 on the guess, all four edges at once (no early exit to mispredict): mostly right.
  const int guess = cell_index(row, lane);
  if (cells_[guess].quad.contains_all_edges(p)) return guess;
  // When it fails, step across the first violated edge (lanes differ in width).
  for (int step = 0; step <= params_.lanes + 2; ++step) {
    const int edge = cells_[cell_index(row, lane)].quad.first_violated_edge(p);
    switch (edge) {
      case -1: return cell_index(row, lane);
      case 0: --row; break;   // rear
      case 1: ++lane; break;  // right
      case 2: ++row; break;   // front
      case 3: --lane; break;  // left
    }
    if (!has_cell(row, lane)) return std::nullopt;
  }
  return std::nullopt;
}

int DrivabilityMap::lane_at(double x, double z) const {
  if (auto idx = locate({x, z})) return cells_[*idx].lane;
  const double z_min = row_start_z(0), z_max = row_start_z(params_.rows);
  if (z >= z_min && z <= z_max) return kLaneUnknown;  // inside the rows but outside every lane
  double xs[32];
  geometry_.boundaries_x(z, xs);
  const int m = lanes_per_side();
  for (int s = 0; s < params_.lanes; ++s) {
    if (x >= xs[s] && x <= xs[s + 1]) return s - m;
  }
  return kLaneUnknown;
}

void DrivabilityMap::mark_point(const Eigen::Vector2d& p, int object_index, const TrackedObject& o) {
  const std::optional<int> idx = locate(p);
  if (!idx) return;
  MapCell& c = cells_[*idx];
  c.occupied = true;
  if (last_marked_by_[*idx] != object_index) {
    last_marked_by_[*idx] = object_index;
    c.occupants.push_back(to_occupant(o));
  }
}

void DrivabilityMap::mark_object(int object_index) {
  const MapObject& mo = objects_[object_index];
  const TrackedObject& now = mo.object;
  // Algorithm 1 on the corners of the footprint now and delta-t ahead (Eq. 7.3, 7.7), plus points
  // along sides longer than occupancy_sample_spacing, so that a truck also marks the cells between
  // its corners.
  const Eigen::Vector2d forward(-std::sin(now.heading), std::cos(now.heading));
  const int footprints = params_.prediction_horizon > 0.0 ? 2 : 1;
  // Points per side (the prediction keeps the size).
  const double spacing = params_.occupancy_sample_spacing;
  const int along = std::max(1, static_cast<int>(std::ceil(now.length / spacing)));
  const int across = std::max(1, static_cast<int>(std::ceil(now.width / spacing)));
  for (int fp = 0; fp < footprints; ++fp) {
    const TrackedObject& o = fp == 0 ? now : mo.predicted;
    Eigen::Vector2d f = forward;
    if (fp == 1) {
      // Its axes then: the current ones turned by yaw_rate dt - ego rotation (no sincos per object
      // for the common yaw_rate = 0, the turn then being -ego rotation).
      double c = ego_heading_change_cos_, sn = -ego_heading_change_sin_;
      if (now.yaw_rate != 0.0) {
        const double turn = o.heading - now.heading;
        c = std::cos(turn);
        sn = std::sin(turn);
      }
      f = Eigen::Vector2d(c * forward.x() - sn * forward.y(), sn * forward.x() + c * forward.y());
    }
    const Eigen::Vector2d half_length = 0.5 * o.length * f;
    const Eigen::Vector2d half_width = 0.5 * o.width * Eigen::Vector2d(f.y(), -f.x());
    // Counter-clockwise seen from above: rear-left, rear-right, front-right, front-left.
    const Eigen::Vector2d corners[4] = {o.position - half_length - half_width, o.position - half_length + half_width,
                                        o.position + half_length + half_width, o.position + half_length - half_width};
    for (int k = 0; k < 4; ++k) {
      const int pieces = k % 2 == 0 ? across : along;  // rear, right, front, left sides
      const Eigen::Vector2d& a = corners[k];
      const Eigen::Vector2d step = (corners[(k + 1) % 4] - a) / pieces;
      for (int s = 0; s < pieces; ++s) mark_point(a + s * step, object_index, now);
    }
  }
}

Status DrivabilityMap::update(TimestampNs t, const std::vector<LaneBoundary>& boundaries,
                              const std::vector<TrackedObject>& objects, double ego_speed, double ego_yaw_rate) {
  if (last_update_ && t < *last_update_) {
    return out_of_range("map update at t = " + std::to_string(t) + " ns is before the previous one at " +
                        std::to_string(*last_update_) + " ns; call reset() to start over");
  }
  SURROUND_RETURN_IF_ERROR(check_inputs(boundaries, objects, ego_speed, ego_yaw_rate));
  const double dt = last_update_ ? ns_to_seconds(t - *last_update_) : 0.0;  // [s]
  last_update_ = t;
  ego_speed_ = ego_speed;
  ego_yaw_rate_ = ego_yaw_rate;

  // Geometry (Sec. 7.3.1), rebuilt only when what it is built from changed.
  const double path_curvature = path_curvature_of(ego_speed, ego_yaw_rate, params_);  // [1/m]
  if (!geometry_built_ || path_curvature != geometry_path_curvature_ ||
      !same_boundaries(boundaries, geometry_boundaries_)) {
    geometry_ = LaneGeometry::build(boundaries, params_, ego_speed, ego_yaw_rate);
    rebuild_geometry();
    geometry_boundaries_.assign(boundaries.begin(), boundaries.end());
    geometry_path_curvature_ = path_curvature;
    geometry_built_ = true;
  }

  // Occupancy (Eq. 7.7, Algorithm 1): every corner, plus points along the sides no more than
  // occupancy_sample_spacing apart, of the footprint now and delta-t ahead (Eq. 7.3, 7.4).
  for (MapCell& c : cells_) {
    c.occupied = false;
    c.occupants.clear();
  }
  std::fill(last_marked_by_.begin(), last_marked_by_.end(), -1);
  const double horizon = params_.prediction_horizon;
  const ego::EgoDelta ego_ahead = ego::ego_motion_arc(ego_speed, ego_yaw_rate, horizon);
  const Eigen::Matrix2d to_ahead_frame = ego::rotation_matrix(-ego_ahead.rotation);
  ego_heading_change_ = ego_ahead.rotation;
  ego_heading_change_cos_ = to_ahead_frame(0, 0);
  ego_heading_change_sin_ = to_ahead_frame(0, 1);  // R(-a) = [[cos a, sin a], [-sin a, cos a]]
  objects_.resize(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    MapObject& mo = objects_[i];
    mo.object = objects[i];
    mo.predicted = predict_object(objects[i], horizon, params_.prediction_accel_sigma, ego_ahead, to_ahead_frame);
    mo.lane = lane_at(objects[i].position.x(), objects[i].position.y());
    mark_object(static_cast<int>(i));
  }

  // P(D) per cell: Markov prediction (Eq. 7.8), then Bayes on each observation (Eq. 7.5-7.7), min.
  const double decay = chain_.decay(dt);
  for (MapCell& c : cells_) {
    const double prior = chain_.predict_with_decay(c.probability_drivable, decay);
    c.probability_given_vehicles = bayes_update(prior, vehicle_model_, !c.occupied);
    c.probability_given_lanes = bayes_update(prior, lane_model_, c.lane_passable);
    c.probability_drivable = std::min(c.probability_given_vehicles, c.probability_given_lanes);
  }
  export_cells();
  return Status::ok_status();
}

void DrivabilityMap::export_cells() {
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const MapCell& c = cells_[i];
    DrivabilityCell& e = exported_[i];
    e.row = c.row;
    e.lane = c.lane;
    e.corners = c.quad.corners;
    e.probability_drivable = c.probability_drivable;
    e.occupant_track_ids.clear();
    for (const Occupant& o : c.occupants) e.occupant_track_ids.push_back(o.track_id);
  }
}

}  // namespace surround::dpdm

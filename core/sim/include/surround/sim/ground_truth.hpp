// Ground truth of a World in the ego frame, in the drive format's types: the ego state, every
// vehicle near the ego vehicle, and the up-to-four lane boundaries around the ego lane as the
// clothoid of Eq. 7.1, fitted by least squares to the true boundary for z in [0, 40] m.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "surround/common/types.hpp"
#include "surround/drive/drive.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/world.hpp"

namespace surround::sim {

struct GroundTruthParams {
  double max_vehicle_distance = 150.0;  // [m] vehicles farther from the ego origin are left out
  double fit_min_z = 0.0;               // [m] range of the boundary fit ahead of the ego origin
  double fit_max_z = 40.0;              // [m]
  double fit_sample_spacing = 1.0;      // [m] along the road
  double marking_lookahead = 5.0;       // [m] the marking type is read this far ahead of the ego vehicle
};

// Ego-frame points (x, z) of a road boundary, sampled every spacing [m] along the road, with z in
// [z_min, z_max]; empty if the boundary does not exist there.
std::vector<Eigen::Vector2d> boundary_points(const World& world, int boundary, double z_min, double z_max, double spacing);

// Least-squares x(z) = c3 z^3 + c2 z^2 + c1 z + c0 -> Eq. 7.1 parameters
// (L0 = c0, psi = atan c1, C0 = 2 c2, C1 = 6 c3); nullopt with fewer than 6 points.
std::optional<LaneBoundary> fit_clothoid(const std::vector<Eigen::Vector2d>& points);

// Eq. 7.1 without Eq. 7.2's linear extension (the fitted polynomial itself).
double clothoid_x(const LaneBoundary& boundary, double z);

drive::EgoTruth ego_truth(const World& world);
std::vector<LaneBoundary> lane_boundaries(const World& world, const GroundTruthParams& params = {});
drive::GroundTruthFrame ground_truth(const World& world, const GroundTruthParams& params = {});

// Sets image_box of every vehicle of frame that the renderer drew (matched by id); the others
// keep nullopt.
void attach_image_boxes(const std::vector<RenderedVehicle>& rendered, drive::GroundTruthFrame& frame);

}  // namespace surround::sim

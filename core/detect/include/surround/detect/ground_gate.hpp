// Ground-plane size gate for vehicle detections (seed Section 5.4: vehicles stand on the ground).
//
// A pinhole camera at height H [m] over flat ground, horizon at image row v_h [px]: a vehicle of
// width W [m] whose bottom edge (its contact with the road) is at row v_b has the pixel width
//     w = W (v_b - v_h) / H          (the focal length cancels)
// so w / (v_b - v_h) lies in [W_min / H_max, W_max / H_min] for every vehicle and camera of the
// stated ranges. A detection outside that band cannot be a whole vehicle on the road: a box on a
// part of a near vehicle (a tail lamp, a wheel) is far too narrow for its bottom row, a box whose
// bottom is above the horizon is not on the road at all.
//
// The horizon row is known only to some pixels (pitch of the car and of the road), so the test
// allows v_h anywhere in [horizon_row_px - tol, horizon_row_px + tol]: a box passes when
//     min_width_per_row * (v_b - v_h - tol) <= w <= max_width_per_row * (v_b - v_h + tol)
// and v_b > v_h - tol. A box touching the left or right image edge is a vehicle cut by the border
// (its visible width is only a part of its width): its width only has to stay under the upper
// bound, and its height h instead must be >= min_height_per_row * (v_b - v_h - tol).
#pragma once

#include <vector>

#include "surround/common/config.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"

namespace surround::detect {

struct GroundGateParams {
  bool enabled = false;             // off by default: the detector's output is unchanged
  double horizon_row_px = 0.0;      // [px] image row of the horizon (from calibration or the lanes'
                                    // vanishing point, never from the boxes being gated)
  double horizon_tolerance_px = 10.0;  // [px] how far the true horizon may be from horizon_row_px:
                                       // ~0.5 deg of pitch at a ~1150 px focal length (1280x720)
  // [1] = narrowest vehicle width / highest camera: 1.4 m (small car) / 2.0 m (van or truck cab).
  double min_width_per_row = 0.7;
  // [1] = widest vehicle front / lowest camera: 2.8 m (truck incl. mirrors) / 1.0 m (low car).
  double max_width_per_row = 2.8;
  // [1] for boxes cut by the left/right image edge: lowest vehicle / highest camera, 1.0 m / 2.0 m.
  double min_height_per_row = 0.5;
  double border_margin_px = 1.0;  // [px] a box within this of the left/right image edge is cut by it
  // Only the horizon test (bottom row > horizon_row_px - horizon_tolerance_px), no width or height
  // bound: for boxes whose bottom is not the vehicle's contact with the road (the upper part of an
  // oncoming car seen over a median barrier, which is lower than the camera). Default false.
  bool horizon_only = false;
};

// OK, or kInvalidArgument naming the key (e.g. "ground_gate.max_width_per_row") and its range.
// Checked even when the gate is off, so a bad config fails at once.
Status validate(const GroundGateParams& params);

// Reads the keys of GroundGateParams (enabled, horizon_row_px, horizon_tolerance_px,
// min_width_per_row, max_width_per_row, min_height_per_row, border_margin_px, horizon_only) from a config
// section; every error names the full dotted key.
Result<GroundGateParams> load_ground_gate_params(ConfigReader section);

// Whether a detection's box can be a whole vehicle on the ground (see the top of this file) in an
// image image_width_px wide. True for every box when the gate is off.
bool passes_ground_gate(const ImageDetection& detection, const GroundGateParams& params, int image_width_px);

// The detections that pass, in their order.
std::vector<ImageDetection> apply_ground_gate(std::vector<ImageDetection> detections, const GroundGateParams& params,
                                              int image_width_px);

}  // namespace surround::detect

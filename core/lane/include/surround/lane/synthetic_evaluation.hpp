// Scores the lane tracker on a drive with ground truth (a rendered synthetic drive from
// surround-sim): the seed's Table 5.2 figures — mean absolute error and its standard deviation of
// each boundary's lateral position at 10, 20 and 40 m — plus the share of frames in which each
// boundary was detected and typed right.
//
//   auto drive = surround::drive::read_drive("/tmp/lanes-free-flow");
//   auto eval = surround::lane::evaluate_synthetic_drive(*drive, LaneParams{}, std::nullopt);
//   for (const BoundaryEvaluation& b : eval->boundaries) ... b.at[1].mean_abs_error  // 20 m, [m]
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/drive/drive.hpp"
#include "surround/lane/lane_params.hpp"

namespace surround::lane {

// The look-ahead distances of the seed's Table 5.2.
constexpr std::array<double, 3> kEvaluationDistances = {10.0, 20.0, 40.0};  // [m]

struct ErrorStats {
  int samples = 0;              // frames in which both the estimate and the truth exist
  double mean_abs_error = 0.0;  // [m] mean of |x_est(z) - x_true(z)|
  double std_abs_error = 0.0;   // [m] population standard deviation of |x_est(z) - x_true(z)|
};

struct BoundaryEvaluation {
  BoundaryPosition position = BoundaryPosition::kEgoLeft;
  int frames_with_truth = 0;  // camera frames whose ground truth holds this boundary
  int frames_detected = 0;    // ... of which the tracker reported it
  int frames_type_right = 0;  // ... of which the tracker's marking type equals the truth's
                              // (an undetected boundary is typed "not detected")
  // At kEvaluationDistances, both sides evaluated with lane_boundary_x (Eq. 7.1 to 25 m, Eq. 7.2's
  // linear extension beyond): what the drivability map receives.
  std::array<ErrorStats, kEvaluationDistances.size()> at{};
  // At 40 m with Eq. 7.1 itself on both sides (no extension): the tracker fits z in [6, 40] m of
  // its IPM image and the truth is fitted over z in [0, 40] m, so both polynomials hold there.
  ErrorStats at_40m_polynomial;

  double detected_share() const { return frames_with_truth ? double(frames_detected) / frames_with_truth : 0.0; }
  double type_right_share() const { return frames_with_truth ? double(frames_type_right) / frames_with_truth : 0.0; }
};

// One scored frame, for plots and diagnosis (SyntheticEvaluationOptions::keep_frames).
struct FrameEvaluation {
  TimestampNs timestamp_ns = 0;    // [ns]
  int candidates = 0;              // marking candidates found
  int candidates_on_vehicles = 0;  // ... removed as on a vehicle box
  int vehicle_boxes = 0;           // boxes given to the tracker
  // Lateral position at 20 m of each boundary (left of left lane, ego left, ego right, right of right
  // lane) as estimated and as true [m]; NaN when not reported / not in the truth.
  std::array<double, 4> estimated_20m{};
  std::array<double, 4> true_20m{};
  // The marking type of each boundary as reported (kNotDetected when not reported) and as true
  // (kNotDetected when not in the truth).
  std::array<MarkingType, 4> estimated_type{};
  std::array<MarkingType, 4> true_type{};
};

struct SyntheticEvaluation {
  int frames = 0;                           // camera frames processed
  std::int64_t candidates = 0;              // marking candidates found over all frames
  std::int64_t candidates_on_vehicles = 0;  // ... removed as falling on a vehicle box (Section 5.4.1)
  std::int64_t vehicle_boxes = 0;           // vehicle boxes given to the tracker over all frames
  // Candidates in a box's corner triangle below its ground-contact line (LaneFrameOutput::
  // candidates_beside_vehicles), and of those the ones within kPaintTolerance of a true boundary (paint).
  std::int64_t candidates_beside_vehicles = 0;
  std::int64_t beside_vehicles_on_paint = 0;
  static constexpr double kPaintTolerance = 0.15;  // [m] lateral, at the candidate's z
  int frames_scored = 0;                    // ... with ground truth within max_truth_skew, after the warm-up
  int frames_without_can = 0;               // processed without a CAN speed (none within max_can_skew)
  // Left to right: left of the left lane, ego left, ego right, right of the right lane; a
  // boundary absent from every ground-truth frame is left out.
  std::vector<BoundaryEvaluation> boundaries;

  std::vector<FrameEvaluation> scored_frames;  // with keep_frames only

  const BoundaryEvaluation* find(BoundaryPosition p) const;
};

// Which vehicle boxes the tracker gets (Section 5.4.1): none (the lane tracker alone, Table 5.2's
// first row) or the ground truth's image boxes (an ideal vehicle tracker: every vehicle at least
// partly visible, no misses).
enum class VehicleMasking { kNone, kTruth };

// "none" / "truth"; nullopt for anything else.
std::optional<VehicleMasking> parse_vehicle_masking(const std::string& name);
const char* vehicle_masking_name(VehicleMasking m);

struct SyntheticEvaluationOptions {
  double warm_up = 0.0;          // [s] from the first frame, processed but not scored
  double max_truth_skew = 0.02;  // [s] a frame's ground truth must be this close in time
  double max_can_skew = 0.1;     // [s] the nearest CAN sample must be this close, else no speed is passed
  VehicleMasking mask_vehicles = VehicleMasking::kNone;
  bool keep_frames = false;           // fill SyntheticEvaluation::scored_frames
  double min_visible_fraction = 0.0;  // [-] with kTruth, a vehicle's box is given when more than this share
                                      // of its silhouette is visible (0: every vehicle not wholly hidden)
};

// Runs a fresh LaneTracker over every camera frame of the drive, in order, passing the speed and
// yaw rate of the CAN sample nearest each frame (and, with kTruth, the image boxes of the ground-truth
// frame within max_truth_skew; a drive written before image boxes existed gives none). `camera` overrides drive.camera;
// with neither the tracker estimates its camera. Errors: a drive without camera frames or ground truth, an unreadable
// image, a tracker error (each names the frame).
Result<SyntheticEvaluation> evaluate_synthetic_drive(const drive::Drive& drive, const LaneParams& params,
                                                     const std::optional<camera::PinholeCamera>& camera,
                                                     const SyntheticEvaluationOptions& options = {});

}  // namespace surround::lane

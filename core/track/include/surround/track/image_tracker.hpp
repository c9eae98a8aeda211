// Image-plane multi-vehicle tracking (issue 6, first slice): one interface, two filters.
//   kalman   - constant-velocity Kalman filter per box (seed section 6.3.3, Eq. 6.6-6.7)
//   particle - one Condensation sample set for all vehicles (seed section 3.6, Eq. 3.2-3.4)
// Both share the track management of seed section 5.3.2: a track is tentative until it has
// been seen in confirm_frames consecutive frames, then confirmed with a stable id; a
// confirmed track coasts (predicts) while missed and is dropped after max_missed_frames.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "surround/common/config.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"

namespace surround::track {

struct ImageTrackerParams {
  std::string method = "kalman";  // "kalman" or "particle"

  // Track management (both methods).
  int confirm_frames = 3;     // [frames] consecutive hits to confirm, seed section 5.3.2; [1, 100]
  int max_missed_frames = 5;  // [frames] a track missed this many frames in a row is dropped; [1, 1000]
  // Instant confirmation (our extension, off by default): a new track whose first detection scores
  // >= instant_confirm_score is confirmed on that frame; until it has confirm_frames hits it is
  // still dropped on its first miss (a confident one-frame false positive is reported once, never
  // coasted). 0 = off.
  double instant_confirm_score = 0.0;  // [-] in [0, 1]; 0 = off

  // Association gate: a detection may match a track if IoU >= gate_min_iou, or if the box
  // centres are within gate_max_center_distance_px (catches fast motion with small overlap).
  double gate_min_iou = 0.1;                   // [-] in [0, 1]
  double gate_max_center_distance_px = 40.0;   // [px] in [0, 10000]

  // Track score (both methods): the evidence of a vehicle accumulated over the track's life,
  // an exponentially weighted mean of per-frame evidence e_k starting from no evidence (0):
  //   s_1 = g e_1,  s_k = s_{k-1} + g (e_k - s_{k-1}),
  // e_k = the matched detection's score, or track_score_miss_evidence on a frame without a match.
  // A track seen n frames in a row at detector score p has s = p (1 - (1 - g)^n): young tracks and
  // coasting tracks score low, a persistent vehicle approaches its mean detector score.
  double track_score_gain = 0.3;           // [-] g, weight of the newest frame; (0, 1] (1 = last detection's score)
  double track_score_miss_evidence = 0.0;  // [-] e_k of a frame without a matched detection; [0, 1]

  // Part observations (Kalman only; seed chapter 6: a part of a vehicle is evidence of the vehicle).
  // A detection is a part of a confirmed track (one seen confirm_frames times) when at least
  // part_min_inside_fraction of its area lies inside the track's predicted box, its area is at most
  // part_max_area_ratio of that box's, and it is such a part of no other confirmed track. A
  // detection that small (inside or not) is never a whole-box match for that track; a part never
  // starts a track (it may still be the whole-box
  // match of another, smaller track, e.g. one born on the part before the vehicle's box covered it). When no whole-box detection
  // matches the track, its part keeps it alive: the track counts as seen (missed_frames 0), its
  // box moves by the part's displacement since the previous frame (the part moves with the
  // vehicle; the size is held at the track's, not taken from the part) and is clipped to the image
  // when the image size is known. Limit: a track whose box does not touch the image border (within part_border_margin_px)
  // lives at most part_max_frames frames on parts since its last whole-box match (or since it last
  // touched the border); at the border (a vehicle cut off
  // by the image edge, which the whole-vehicle detector cannot find) it has no limit. The particle
  // tracker ignores these keys. On by default since session 6 (docs/image_tracking.md: development
  // data = the udacity gt clips and synthetic dense seeds 8-10; the thresholds 0.8 and 0.5 are the
  // fusion's part threshold and a round "much smaller", not tuned on the clips).
  bool part_observations = true;
  double part_min_inside_fraction = 0.8;  // [-] in (0, 1]; = fusion.duplicate_max_inside_fraction
  double part_max_area_ratio = 0.5;       // [-] part area / predicted track box area, in (0, 1)
  int part_max_frames = 10;               // [frames] on parts alone away from the border; [0, 1000]
  double part_border_margin_px = 8.0;     // [px] a box this close to an image edge touches it; [0, 1000]
  // The image the detections come from; 0 = unknown (no clipping, every track is off the border).
  double image_width_px = 0;   // [px] in [0, 100000]
  double image_height_px = 0;  // [px] in [0, 100000]

  // Kalman (Eq. 6.7): eta_k ~ N(0, Q), xi_k ~ N(0, R).
  double kalman_process_noise_px_per_s2 = 300.0;          // [px/s^2] white-acceleration std; (0, 1e6]
  double kalman_measurement_noise_px = 4.0;               // [px] std of each measured box value; (0, 1000]
  double kalman_initial_velocity_sigma_px_per_s = 200.0;  // [px/s] std of the unknown initial rates; (0, 1e6]

  // Condensation (Eq. 3.2-3.4). N is the size of the one sample set shared by all vehicles.
  int particle_count = 300;                 // [particles] N, total over all vehicles; [10, 1000000]
  double particle_gamma = 0.25;             // [-] gamma = M / N drawn around detections (Eq. 3.4); (0, 1)
  double particle_position_noise_px = 2.0;  // [px] per-frame std of the centre diffusion; [0, 1000]
  double particle_size_noise_px = 1.0;      // [px] per-frame std of the width/height diffusion; [0, 1000]
  double particle_velocity_noise_px_per_s = 30.0;  // [px/s] per-frame std of the rate diffusion; [0, 1e6]
  double particle_init_spread_px = 3.0;     // [px] std of the initialisation density p(x|z) per box value; (0, 1000]
  double particle_likelihood_sigma_px = 6.0;  // [px] std of the box-corner distance likelihood; (0, 1000]
  std::uint64_t seed = 1;                   // std::mt19937_64 seed (runs are reproducible)
};

// Ok, or INVALID_ARGUMENT naming the first bad field and its allowed range.
Status validate_image_tracker_params(const ImageTrackerParams& params);

// Reads the fields above (same names as keys) from `section` (e.g. cfg.section("image_tracker"))
// over the defaults, then validates; errors name the dotted key ("image_tracker.<key>"). Call
// finish() on the root reader afterwards to catch unknown keys.
Result<ImageTrackerParams> load_image_tracker_params(ConfigReader section);

struct ImageTrack {
  std::int32_t id = -1;          // stable for the life of the track, never reused by one tracker
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  // [px] estimated box
  double velocity_u_px_per_s = 0;  // [px/s] rate of the box centre, image u (right)
  double velocity_v_px_per_s = 0;  // [px/s] rate of the box centre, image v (down)
  bool confirmed = false;        // seen in confirm_frames consecutive frames
  int age_frames = 0;            // [frames] updates since the track was born (1 on its first frame)
  int missed_frames = 0;         // [frames] consecutive frames without a detection (0 = seen now)
  double score = 0;              // [-] track score in [0, 1] (ImageTrackerParams::track_score_gain)
  double detection_score = 0;    // [-] detector score of the last matched detection
  int part_frames = 0;           // [frames] kept alive by part observations since the last whole-box match (0 = none)
};

class ImageTracker {
 public:
  virtual ~ImageTracker() = default;
  // Feeds one frame's detections (possibly none). timestamp_s [s] must be finite and increase
  // strictly from call to call. Returns every live track, tentative and confirmed; callers
  // that want only vehicles filter on `confirmed`.
  virtual Result<std::vector<ImageTrack>> update(const std::vector<ImageDetection>& detections,
                                                 double timestamp_s) = 0;
};

// Validates params and builds the tracker named by params.method.
Result<std::unique_ptr<ImageTracker>> create_image_tracker(const ImageTrackerParams& params);

// Intersection over union of two boxes given as (left, top, width, height) [px]; 0 if disjoint.
double box_iou(double left_a, double top_a, double width_a, double height_a, double left_b, double top_b,
               double width_b, double height_b);

// The share of box a's area that lies inside box b (intersection / area of a); 0 if disjoint.
double box_inside_fraction(double left_a, double top_a, double width_a, double height_a, double left_b, double top_b,
                           double width_b, double height_b);

}  // namespace surround::track

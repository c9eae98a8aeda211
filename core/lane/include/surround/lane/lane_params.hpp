// Parameters of the lane tracker (core/lane), loaded from deploy/config/lane.yaml (section `lane`).
#pragma once

#include "surround/common/config.hpp"
#include "surround/common/status.hpp"

namespace surround::lane {

// The road region the inverse perspective mapped (IPM) image covers, in the ego frame.
struct IpmParams {
  double x_min = -8.0;         // [m] lateral, left edge
  double x_max = 8.0;          // [m] lateral, right edge
  double z_min = 6.0;          // [m] longitudinal, near edge
  double z_max = 40.0;         // [m] longitudinal, far edge
  double resolution_x = 0.05;  // [m/px] across the road
  double resolution_z = 0.10;  // [m/px] along the road (far rows are interpolated anyway)
};

struct FilterParams {
  double sigma_px = 1.5;              // [px] scale of the second derivative of Gaussian (Eq. 5.4), IPM columns
  double min_ridge_response = 5.0;    // grey levels: scale-normalised -G2 at theta_min a candidate needs
  double max_marking_slope = 0.45;    // |dx/dz| of a marking's direction kept as a candidate
  double min_side_contrast = 3.0;     // grey levels a candidate must exceed the IPM on both sides by, at
                                      // 2.5 sigma_px: a painted stripe is brighter than the road on both sides,
                                      // a car's or kerb's edge (a step) is not
};

struct FitParams {
  int ransac_iterations = 100;     // Section 5.3.1: 100 iterations of RANSAC
  double inlier_tolerance = 0.15;  // [m] lateral residual of an inlier
  int min_inliers = 12;            // candidates a boundary fit needs
  double min_length = 3.0;         // [m] z extent the inliers of one boundary must span
  double search_gate = 0.7;        // [m] lateral gate around a predicted boundary when tracked
  int seed = 1;                    // RANSAC random stream (deterministic runs)
  double initial_max_curvature = 0.003;  // [1/m] |C| of Eq. 5.5 a fit without a track may have (radius >= 167 m);
                                         // a car's edge stretched by the IPM bends far more
  double initial_search_length = 20.0;   // [m] z extent from ipm.z_min of the candidates whose histograms seed a
                                         // fit without a track
  double initial_heading_sigma = 0.1;    // [-] Gaussian prior on the lane heading dX/dZ of a fit without a track
                                         // (against the vanishing point's road direction; lane changes reach
                                         // ~0.05-0.1) that weighs the hypotheses' inlier weight; 0: none
  bool complete_lane = true;             // a fit without a track that found one ego boundary looks for the other
                                         // one parallel to it, a lane width away, over the whole IPM
  // With vehicle boxes: a fit without a track whose two ego sides put the lead vehicle (the widest box on the
  // camera's path within lead_vehicle_max_range) more than lead_vehicle_max_offset from the lane's centre
  // replaces the side farther from it by the nearer side mirrored about the vehicle (a side hidden under a
  // neighbouring car, where the fit found the car's edge). Without boxes nothing changes.
  bool lead_vehicle_centring = true;
  double lead_vehicle_max_offset = 0.5;  // [m] a vehicle's lateral freedom in its lane (half of a 3.5 m lane less
                                         // a 1.8 m car is 0.85 m; drivers keep within ~0.3 m) plus its box's error
  double lead_vehicle_max_range = 25.0;  // [m] z of the lead vehicle's box bottom; a few pixels of a far box's
                                         // centre are decimetres (CULane: cars at 35 m moved correct lines; the
                                         // jam's lead car reads 20 m, so 20 m drops it; docs/lanes.md)
  double lead_vehicle_min_width = 1.2;   // [m] narrowest lead vehicle box (narrower: a fragment of a car)
  // Before mirroring, the kept side's offset and heading are refitted to its own paint (within
  // lead_vehicle_refit_gate of it, the joint curvature held): the joint fit's heading was shared with the car's
  // edge that is being replaced.
  bool lead_vehicle_refit_kept_side = true;
  double lead_vehicle_refit_gate = 0.4;  // [m] lateral gate around the kept side for its refit (0.3-0.5 measured)
};

struct TrackParams {
  // Process noise of Eq. 5.6 as standard deviations per sqrt(second).
  double sigma_phi = 0.25;          // [m/sqrt(s)] lateral position in the lane
  double sigma_phi_rate = 0.01;     // [1/sqrt(s)] d(phi)/d(distance travelled)
  double sigma_slope = 0.03;        // [1/sqrt(s)] boundary slopes b_l, b_r
  double sigma_curvature = 5e-4;    // [1/(m sqrt(s))] C of Eq. 5.5
  double sigma_width = 0.05;        // [m/sqrt(s)] lane width
  // Measurement noise of y = (X_l(0), X_r(0), b_l, b_r, C).
  double meas_sigma_offset = 0.10;  // [m]
  double meas_sigma_slope = 0.01;   // [-]
  double meas_sigma_curvature = 3e-4;  // [1/m]
  double default_speed = 0.0;       // [m/s] used when the caller gives no ego speed
  double max_coast = 1.5;           // [s] a boundary without measurements for longer is dropped
  double min_lane_width = 2.4;      // [m] narrowest lane a new boundary hypothesis may give
  // A tracked outer boundary may follow its lane while it narrows below min_lane_width (an on-ramp's or a
  // dropped lane's taper), down to this width; it must narrow smoothly: by at most max_taper per metre
  // travelled (plus the track's 2-sigma uncertainty) and with |slope| <= max_taper. Road design tapers are
  // 1:15 (urban, 50 km/h) to 1:70 (motorway), so 0.1 (1:10) admits every real one.
  double min_tracked_lane_width = 0.5;  // [m] in (0, min_lane_width]
  double max_taper = 0.1;               // [m/m] rate of change of an outer lane's width along the road
  double max_lane_width = 5.0;      // [m]
  double prior_lane_width = 3.6;    // [m] width assumed when only one ego boundary is seen
  double lane_change_margin = 0.15; // [m] a boundary this far past the camera triggers a re-index
};

struct MarkingParams {
  double z_max = 30.0;              // [m] the marking pattern is read from z_min of the IPM to here
  double relative_threshold = 0.4;  // a row is painted when its response exceeds this share of the 90th percentile
  double solid_coverage = 0.70;     // painted share of rows above which a boundary is solid
  double min_coverage = 0.06;       // painted share below which it is not detected
  double max_dot_length = 0.6;      // [m] painted runs shorter than this (on average) are Botts' dots
  double max_dot_gap = 2.5;         // [m] gaps shorter than this (on average, >= 3 runs) are Botts' dots too:
                                    // far dots smear to ~1 m runs in the IPM, but dashes leave ~9 m gaps
  double solid_min_run = 8.0;       // [m] a painted run this long makes a boundary solid even below solid_coverage
                                    // (a vehicle hides part of it); dashes are 3 m (US) to 6 m (EU, China)
  double smoothing = 0.2;           // weight of one frame's vote in the temporal filter, (0, 1]
  // Occlusion: samples outside the image / IPM or under a vehicle box are unknown, neither paint nor gap.
  double min_observed_length = 8.0; // [m] observed profile below which a frame does not vote (the filtered type
                                    // is kept): too little to see a dash and its gap, or a solid run
  double min_gap_length = 2.0;      // [m] seen bare road this long is a dash gap; shorter holes are worn paint
                                    // (dash gaps are >= 3 m, Botts' dots' ~0.9 m are caught before)
  double unseen_support = 0.5;      // [-] support of a frame without a fit whose predicted outer boundary still runs
                                    // over a painted run of >= fit.min_length (between dashes); a fitted frame
                                    // gives ~1, an unseen one 0. In [0, 1]
  double max_hidden_travel = 18.0;  // [m] while an outer boundary unseen for less than this distance travelled is partly
                                    // unobservable, its confidence weighs only the observed share of its profile;
                                    // 18 m is the longest dash cycle (6 m dash + 12 m gap): between dashes, not
                                    // behind a vehicle for long
  // Evidence along the road (marking_accumulator.hpp): with a measured ego speed, each boundary's samples are
  // kept by road position (odometer + z) and the type is voted on the last accumulate_length metres up to the
  // far end of the view, so frames that each see a few metres of a line add up. false: each frame votes alone.
  bool accumulate = true;
  double accumulate_length = 30.0;  // [m] road behind the far end of the view voted on, >= z_max - ipm.z_min (the
                                    // 24 m view): 6 m behind its near end; 40 m kept an old solid type ~0.4 s too
                                    // long after a solid -> dashed change (docs/lanes.md)
  double accumulate_bin = 0.1;      // [m] bin size along the road, in (0, 1]; 0.1 = the IPM's row spacing
  // Accumulated profiles only (session 8): a sample above this share of the 90th percentile (and above
  // filter.min_ridge_response) is paint too when it joins, through such samples, a run above relative_threshold
  // (hysteresis, as Canny's edges). The IPM smears a line the more, the farther and the more lateral it is (one
  // image row spans ~0.6 m of road at 22 m, where an outer line shifts ~4 px per image row), so an outer line's
  // response beyond ~22 m is ~1/3 of its near one, and one threshold over the 30 m window, whose bins were seen at
  // different distances, read that far paint as bare road or as dots. 0.15 joined dashes through the weak
  // responses in their gaps (dense seed 2 left-of-left 96.7 -> 91.2 %); 0.25 did not (docs/lanes.md).
  // In [0, 1], <= relative_threshold; 0: off (before session 8). Off by default: 0.25 fixed development drives
  // (urban-4 left-of-left 92.3 -> 98.5 %) but on the fresh seeds 7-8 it joined far-smeared Botts' dots into solid
  // runs (dense-8 left-of-left 80.6 -> 61.7 %, merge-8 95.1 -> 91.2 % with the boxes), so the held-out seeds decide.
  double weak_threshold = 0.0;
  // Hidden ego boundary (session 8): an ego boundary without a fit while the other ego side is fitted in the same
  // frame lies at the tracked lane width from it. It is held (reported, and tracked for its outer neighbour) for
  // up to this distance travelled since it was last fitted, unless the frame's observed part of it contradicts
  // its type (seen bare road longer than its type's gaps); a frame showing paint on it supports it
  // (unseen_support), one seeing only a stretch its type allows is neutral. 0: off (before session 8). [m]
  double hold_ego_travel = 60.0;
  // Hidden outer boundary (session 8): while unseen for up to this distance travelled, its confidence weighs only
  // the observed share of its profile (as within max_hidden_travel), and it stays tracked beyond track.max_coast
  // while that confidence is reportable: a truck alongside hides an outer line for 2-3 s (merge seed 4). 0: off,
  // max_hidden_travel and max_coast alone (before session 8). [m]
  double hold_hidden_travel = 60.0;
  // Accumulated evidence (session 8): samples up to this much farther than an unobserved stretch (a vehicle's box)
  // are not written either, beyond the ridge filter's radius: there the IPM's rows come from image rows spanning
  // ~0.5 m of road each, so they carry the box's edge, and that edge, written anew each frame as the vehicle moves
  // along, left a row of short "paint" pieces one frame's travel apart that read as Botts' dots (free-flow seed 3
  // left-of-left). In [0, 5] m; 0: off (before session 8).
  double far_guard = 0.5;
  double max_dash_gap = 12.0;       // [m] longest bare stretch a dashed line shows between dashes (US 9 m)
};

struct CalibrationParams {
  // Used only without a calibration file: a pinhole camera whose pitch and yaw come from the
  // vanishing point estimated from the lanes.
  double default_height = 1.3;          // [m] camera height above the road
  double default_focal_ratio = 0.9;     // fx = fy = this * image width [px]
  double horizon_smoothing = 0.1;       // weight of one frame's vanishing point, (0, 1]
  double rebuild_threshold_px = 1.0;    // [px] the IPM maps are rebuilt when the vanishing point moves more
  bool refine_with_calibration = false; // also refine pitch/yaw of a given calibration from the lanes
};

struct OutputParams {
  double min_confidence = 0.3;  // boundaries below this confidence are not reported
  double polyline_z_max = 80.0; // [m] the image polyline runs from the image bottom up to this distance
  double polyline_step = 1.0;   // [m] spacing of polyline points on the ground
  // An ego boundary not seen this frame while the other one is (e.g. hidden under vehicles) is still
  // reported at the tracked lane width (the measured width, or track.prior_lane_width, for a fresh track),
  // with this share of the seen side's confidence, if that reaches min_confidence. 0 (the default): never;
  // on the CULane sample it added about as many wrong boundaries as right ones (docs/lanes.md).
  double inferred_confidence = 0.0;  // [-] in [0, 1]; e.g. 0.5
};

// Section 5.4.1: marking candidates that fall on tracked vehicles are removed before the fit.
struct VehicleMaskParams {
  double marking_size_px = 5.0;  // [px] n: each candidate, mapped into the image by Eq. 5.7, is an n x n
                                 // rectangle there; it is removed when it overlaps a vehicle box (Eq. 5.8)
  double box_margin_px = 0.0;    // [px] each vehicle box grows by this on every side first
  bool mask_ridge = false;       // also zero the ridge image under the boxes (and drop candidates on those IPM
                                 // cells); the marking stage treats samples under a box as unknown either way
  // Session 7 (issue 6): a box beside the vanishing point also covers the road beside the vehicle's side face.
  // With ground_contact a candidate in such a box is removed only if it lies on the vehicle's side of its
  // ground-contact line: the ground line along the road direction (towards the vanishing point) at
  // vehicle_width (towards the image centre) from the box's bottom corner away from it. A box straddling the vanishing
  // point's column keeps the full rectangle.
  bool ground_contact = false;
  double vehicle_width = 3.0;    // [m] lateral distance from the box's outer bottom corner to the vehicle's near
                                 // side (cars 1.75-1.95 m, trucks 2.5 m in the simulator); range [0, 5]. 3.0: the
                                 // value measured best on the development drives (smaller values kept more road
                                 // beside cars and raised the lane error; docs/lanes_integration.md, session 7)
  // Session 8 (issue 6): the false candidates a vehicle makes lie mostly just outside its box (the ridge
  // filter's lobe on the road side of the dark body's or shadow's edge). A candidate within fringe_px of a box
  // (but not removed by it) is kept only if it is brighter than the IPM on both sides (at the filter's
  // 2.5 sigma_px) by fringe_side_contrast: paint beside a vehicle is a bright bar, an edge's lobe is not.
  double fringe_px = 12.0;             // [px] width of the band around each (grown) box; 0 switches it off; [0, 50];
                                       // on by default since session 8's second pass (with the relative test below)
  double fringe_side_contrast = 60.0;  // [grey levels] of the IPM image; [0, 255]; 60 is just below the rendered
                                       // paint's contrast in a shadow band (0.55 x 130) and at the asphalt-to-shadow
                                       // step (95 - 35): the value measured best on the development drives
  // Session 8, second pass: a bar test that does not depend on absolute grey levels. With
  // fringe_relative_contrast > 0 the fringe's threshold is that fraction of the frame's own reference
  // contrast, the fringe_reference_quantile of the side contrasts of the candidates outside every grown box
  // (mostly the frame's visible paint), instead of fringe_side_contrast. Fewer than 8 reference candidates:
  // the fringe removes nothing that frame.
  double fringe_relative_contrast = 0.4;   // [-] fraction of the reference contrast; 0 = off (absolute); [0, 2]
  double fringe_reference_quantile = 0.9;  // [-] quantile of the reference candidates' side contrasts; [0, 1]
};

struct LaneParams {
  IpmParams ipm;
  FilterParams filter;
  FitParams fit;
  TrackParams track;
  MarkingParams marking;
  CalibrationParams calibration;
  OutputParams output;
  VehicleMaskParams vehicle_mask;
};

// Reads the keys of `section` (e.g. cfg.section("lane")) over the defaults; errors name the key
// and its range. Call finish() on the root reader afterwards to catch unknown keys.
Result<LaneParams> load_lane_params(ConfigReader section);

}  // namespace surround::lane

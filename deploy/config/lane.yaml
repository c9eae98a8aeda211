# Lane tracker (core/lane). Every key is optional; the values shown are the defaults.
lane:
  # Road region of the inverse perspective mapped (IPM) image, in the ego frame (origin at the
  # rear axle on the ground, x right, z forward) [m]
  ipm:
    x_min: -8.0          # [m] left edge, range [-30, 0]
    x_max: 8.0           # [m] right edge, range [0, 30]
    z_min: 6.0           # [m] near edge, range [1, 50]; keep it beyond the bonnet
    z_max: 40.0          # [m] far edge, range [5, 150]; must exceed z_min
    resolution_x: 0.05   # [m/px] across the road, range [0.01, 0.5]
    resolution_z: 0.10   # [m/px] along the road, range [0.01, 1]
  # Steerable filters (Eq. 5.4) and marking candidates
  filter:
    sigma_px: 1.5              # [px] Gaussian scale in IPM columns, range [0.5, 10]; ~ marking width / 2
    min_ridge_response: 5.0    # grey levels of -G2(theta_min) a candidate needs, range [0.1, 255]
    max_marking_slope: 0.45    # largest |dx/dz| of a candidate's direction, range [0.05, 2]
    min_side_contrast: 3.0     # grey levels a candidate must be brighter than the road 2.5 sigma_px to each side
                               # (a stripe, not a car's or kerb's edge), range [0, 255]
  # RANSAC fit of the parabolic road model (Eq. 5.5)
  fit:
    ransac_iterations: 100     # Section 5.3.1 uses 100, range [1, 10000]
    inlier_tolerance: 0.15     # [m] lateral residual of an inlier, range [0.01, 1]
    min_inliers: 12            # candidates a boundary needs, range [3, 10000]
    min_length: 3.0            # [m] z extent of a boundary's inliers, range [0, 100]
    search_gate: 0.7           # [m] lateral gate around a predicted boundary, range [0.1, 3]
    seed: 1                    # RANSAC random seed (runs are deterministic), range [0, 2^31-1]
    initial_max_curvature: 0.003  # [1/m] largest |C| of a fit without a track (radius >= 167 m), range [1e-5, 0.1]
    initial_search_length: 20.0   # [m] z extent from ipm.z_min of the candidates whose x-histograms seed a fit without
                                  # a track, range [1, 150]
    initial_heading_sigma: 0.1    # [-] Gaussian prior on a first fit's lane heading dX/dZ against the vanishing point's
                                  # road direction (lane changes reach ~0.05-0.1), weighing its hypotheses; 0: none,
                                  # range [0, 1]
    complete_lane: true           # a fit without a track that found one ego boundary looks for the other one parallel
                                  # to it, a lane width away, over the whole IPM (worn or partly hidden paint)
    lead_vehicle_centring: true   # with vehicle boxes: a fit without a track whose lane puts the lead vehicle (widest box
                                  # on the camera's path) off its centre has its farther side mirrored about the vehicle
                                  # (a boundary hidden under a neighbouring car, found as the car's edge)
    lead_vehicle_max_offset: 0.5  # [m] lead vehicle's distance from the fitted lane's centre that is tolerated, range [0, 5]
    lead_vehicle_max_range: 25.0  # [m] farthest lead vehicle (its box's bottom on the ground), range [1, 200]
    lead_vehicle_min_width: 1.2   # [m] narrowest lead vehicle box (narrower: a fragment of a car), range [0, 10]
    lead_vehicle_refit_kept_side: true  # before mirroring, the kept side's offset and heading are refitted to its own
                                        # paint (the joint fit's heading was shared with the replaced car edge)
    lead_vehicle_refit_gate: 0.4  # [m] lateral gate around the kept side for that refit, range [0.05, 3]
  # Kalman tracking of the lane state (Eq. 5.6); process noise per sqrt(second)
  track:
    sigma_phi: 0.25            # [m/sqrt(s)] lateral position in the lane, range [1e-4, 10]
    sigma_phi_rate: 0.01       # [1/sqrt(s)] d(phi)/d(distance), range [1e-6, 1]
    sigma_slope: 0.03          # [1/sqrt(s)] boundary slopes b_l, b_r, range [1e-6, 1]
    sigma_curvature: 0.0005    # [1/(m sqrt(s))] C of Eq. 5.5, range [1e-8, 0.1]
    sigma_width: 0.05          # [m/sqrt(s)] lane width, range [1e-5, 5]
    meas_sigma_offset: 0.10    # [m] measured X_l(0), X_r(0), range [1e-3, 5]
    meas_sigma_slope: 0.01     # [-] measured b_l, b_r, range [1e-5, 1]
    meas_sigma_curvature: 0.0003  # [1/m] measured C, range [1e-7, 0.1]
    default_speed: 0.0         # [m/s] ego speed when none is given, range [0, 100]
    max_coast: 1.5             # [s] a boundary unseen for longer is dropped, range [0, 60]
    min_lane_width: 2.4        # [m] range [1, 10]
    max_lane_width: 5.0        # [m] range [1, 10]; must exceed min_lane_width
    min_tracked_lane_width: 0.5  # [m] a tracked outer lane may taper (on-ramp end) down to this, range [0.05, 10];
                               # <= min_lane_width (the narrowest a new lane may start at)
    max_taper: 0.1             # [m/m] an outer lane's width may change by this per metre along the road (design
                               # tapers are 1:15-1:70), range [0, 1]
    prior_lane_width: 3.6      # [m] assumed when only one ego boundary is seen; within [min, max]
    lane_change_margin: 0.15   # [m] a boundary this far past the camera re-indexes the lanes, range [0, 2]
  # Marking type from the response profile along each boundary
  marking:
    z_max: 30.0                # [m] the profile runs from ipm.z_min to here, range [5, 150]
    relative_threshold: 0.4    # a sample is painted above this share of the profile's 90th percentile, range [0.05, 1]
    solid_coverage: 0.70       # painted share from which a boundary is solid, range [0.1, 1]
    min_coverage: 0.06         # painted share below which it is not detected, range [0, 1]; < solid_coverage
    max_dot_length: 0.6        # [m] mean painted run below which it is Botts' dots, range [0.05, 5]
    max_dot_gap: 2.5           # [m] with >= 3 runs, a mean gap below this is Botts' dots too (far dots smear), range [0.1, 20]
    solid_min_run: 8.0         # [m] a painted run this long reads solid even below solid_coverage (a vehicle
                               # hides the rest; dashes are 3-6 m), range [0.5, 150]
    smoothing: 0.2             # weight of one frame in the temporal vote, range [0.01, 1]
    # Samples outside the image / IPM or under a vehicle box are unknown, neither paint nor gap
    min_observed_length: 8.0   # [m] a frame observing less of the boundary keeps the filtered type, range [0, 150]
    min_gap_length: 2.0        # [m] seen bare road this long is a dash gap (shorter: worn paint), range [0.1, 50]
    unseen_support: 0.5        # [-] confidence support of an unfitted frame whose predicted outer boundary still runs
                               # over >= fit.min_length of paint (between dashes), range [0, 1]
    max_hidden_travel: 18.0    # [m] an outer boundary unseen for less than this distance travelled loses confidence
                               # only by the observed share of its profile (the longest dash cycle), range [0, 1000]
    # Evidence along the road: with a measured ego speed each boundary's samples are kept by road position
    # (odometer + z) and the type is voted on the accumulated profile (newest observation per 0.1 m wins)
    accumulate: true           # false: each frame votes on its own profile (the behaviour before session 6)
    accumulate_length: 30.0    # [m] road up to the far end of the view voted on, range [1, 1000];
                               # >= marking.z_max - ipm.z_min (the view, 24 m)
    accumulate_bin: 0.1        # [m] bin size along the road, range [0.01, 1]
    # Session 8 (issue 4, new seeds)
    weak_threshold: 0.0        # accumulated profile: a sample above this share of its 90th percentile is paint when
                               # joined to paint (hysteresis; far outer paint is ~1/3 of near), range [0, 1], 0: off (default;
                               # 0.25 fixed development drives, hurt fresh seeds 7-8: docs/lanes.md)
    hold_ego_travel: 60.0      # [m] an unfitted ego side is held while the other side is fitted, range [0, 1000], 0: off
    hold_hidden_travel: 60.0   # [m] a hidden outer boundary is held past track.max_coast, range [0, 1000], 0: off
    max_dash_gap: 12.0         # [m] longest bare stretch between dashes (a held dashed side), range [0.5, 100]
    far_guard: 0.5             # [m] accumulated samples this much beyond a vehicle box (plus the filter radius) are
                               # not written (they carry the box's edge), range [0, 5], 0: off
  # Without a calibration file: a default camera pitched/yawed to the estimated vanishing point
  calibration:
    default_height: 1.3        # [m] camera height, range [0.2, 10]
    default_focal_ratio: 0.9   # fx = fy = this * image width [px], range [0.1, 10]
    horizon_smoothing: 0.1     # weight of one frame's vanishing point, range [0.001, 1]
    rebuild_threshold_px: 1.0  # [px] vanishing point motion that rebuilds the IPM maps, range [0, 100]
    refine_with_calibration: false  # also refine a given calibration's pitch and yaw from the lanes
  # What process() reports
  output:
    min_confidence: 0.3        # boundaries below this confidence are not reported, range [0, 1]
    polyline_z_max: 80.0       # [m] the image polyline runs up to this distance, range [5, 500]
    polyline_step: 1.0         # [m] largest spacing of polyline points on the ground, range [0.05, 20]
    inferred_confidence: 0.0   # > 0: an ego boundary unseen this frame while the other is seen (hidden by
                               # vehicles) is reported at the tracked lane width with this share of the seen
                               # side's confidence if that reaches min_confidence (e.g. 0.5); 0 = never
                               # (on the CULane sample it added as many wrong as right boundaries), range [0, 1]
  # Seed 5.4.1: marking candidates on tracked vehicles (the pipeline passes the last frame's camera
  # vehicles when pipeline.lane_vehicle_mask is on) are removed before the road model fit
  vehicle_mask:
    marking_size_px: 5.0       # [px] n: a candidate mapped into the image (Eq. 5.7) is an n x n box there, range [1, 100]
    box_margin_px: 0.0         # [px] vehicle boxes grow by this on every side first, range [0, 200]
    mask_ridge: false          # also zero the ridge image under the boxes and drop candidates on those IPM cells (the
                               # marking stage treats samples under a box as unknown with or without it)
    ground_contact: false      # session 7 (issue 6): a box wholly left or right of the vanishing point removes a candidate only
                               # on the vehicle's side of its ground-contact line (the road line towards the vanishing point at
                               # vehicle_width from the box's outer bottom corner); the corner triangle below it, road beside
                               # the vehicle's side face, is kept. false: every box is a full rectangle (mask_ridge and the
                               # marking stage use the rectangle either way)
    vehicle_width: 3.0         # [m] lateral distance from the box's outer bottom corner to the vehicle's near side
                               # (cars 1.75-1.95 m, trucks 2.5 m in the simulator), range [0, 5]; 2.0 and 2.4 (nearer
                               # the true widths) raised the lane error on the development drives, 3.0 did not
    fringe_px: 12.0            # session 8 (issue 6): > 0: a candidate within this many px of a (grown) box, not removed by it,
                               # stays only if it is brighter than the IPM on both sides (at 2.5 filter.sigma_px) by
                               # fringe_side_contrast (paint beside a vehicle is a bright bar; the filter's lobe beside a dark
                               # body's or shadow's edge is not); 0 = off, range [0, 50]; 12 (on) since session 8's second pass
    fringe_side_contrast: 60.0 # [grey levels] of the IPM image, range [0, 255]
    fringe_relative_contrast: 0.4   # session 8, second pass: > 0: the fringe's threshold is this fraction of the frame's own
                                    # reference contrast (below) instead of fringe_side_contrast, range [0, 2]; 0 = absolute
    fringe_reference_quantile: 0.9  # quantile of the side contrasts of the candidates outside every grown box (mostly the
                                    # frame's visible paint), range [0, 1]; fewer than 8 such candidates: no fringe that frame

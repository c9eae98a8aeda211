// Parameters of the Dynamic Probabilistic Drivability Map, loaded from deploy/config/dpdm.yaml.
#pragma once

#include "surround/common/config.hpp"
#include "surround/common/status.hpp"

namespace surround::dpdm {

struct DpdmParams {
  // Cell geometry (Sec. 7.3.1).
  int rows = 20;                     // cells along the road; row 0 is the rearmost
  int rows_behind = 10;              // rows behind z = 0; the ego's row spans [0, cell_length)
  int lanes = 5;                     // odd: the ego lane and (lanes - 1) / 2 lanes on each side
  double cell_length = 5.0;          // [m] one car length
  double default_lane_width = 3.7;   // [m] used when no pair of adjacent boundaries gives a width
  double min_lane_width = 2.5;       // [m] narrower measured lanes are rejected; also the floor kept everywhere
  double max_lane_width = 5.5;       // [m] wider measured lanes are rejected
  // Below this ego speed the lanes are straight when no boundary is known; above, they follow the
  // ego's path curvature -yaw_rate / speed.
  double min_speed_for_path_curvature = 2.0;  // [m/s]

  // Objects (Eq. 7.3, 7.7, Algorithm 1).
  double prediction_horizon = 0.1;        // [s] delta-t objects are predicted ahead; both footprints occupy
  double prediction_accel_sigma = 1.0;    // [m/s^2] white acceleration noise of the Eq. 7.3 covariance prediction
  double occupancy_sample_spacing = 5.0;  // [m] points along an object's sides besides its corners

  // Two-state Markov chain over each cell (Eq. 7.8), given for one step of transition_period.
  double transition_period = 0.1;           // [s]
  double p_drivable_given_drivable = 0.9;   // P(D_{k+1} | D_k)
  double p_drivable_given_blocked = 0.2;    // P(D_{k+1} | not D_k); must not exceed the one above
  double initial_probability = 0.5;         // P(D) of every cell before its first observation

  // Observation likelihoods (Eq. 7.5-7.7). "free"/"pass" is the observation 1.0 of Eq. 7.7/7.6.
  double p_vehicle_free_given_drivable = 0.95;  // P(V = 1 | D)
  double p_vehicle_free_given_blocked = 0.05;   // P(V = 1 | not D)
  double p_lane_pass_given_drivable = 0.95;     // P(L = 1 | D)
  double p_lane_pass_given_blocked = 0.05;      // P(L = 1 | not D)
  bool undetected_marking_blocks = true;        // Eq. 7.6: a boundary not detected may not be crossed
};

// Checks ranges and cross-key constraints; the message names the field.
Status validate(const DpdmParams& params);

// Reads the keys of `section` (e.g. cfg.section("dpdm")) over the defaults; errors name the key
// and the allowed range. Call finish() on the root reader afterwards to catch unknown keys.
Result<DpdmParams> load_dpdm_params(ConfigReader section);

}  // namespace surround::dpdm

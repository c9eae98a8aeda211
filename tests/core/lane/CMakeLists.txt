surround_test(lane_test
  SOURCES ground_homography_test.cpp steerable_filter_test.cpp road_model_test.cpp lane_kalman_test.cpp
          lane_tracker_test.cpp lane_params_test.cpp lane_metrics_test.cpp real_data_test.cpp marking_classifier_test.cpp
          synthetic_evaluation_test.cpp vehicle_mask_test.cpp lane_width_prior_test.cpp
          lane_occlusion_test.cpp marking_accumulator_test.cpp lane_completion_test.cpp lane_hold_test.cpp
          lead_vehicle_centring_test.cpp lead_vehicle_refit_test.cpp vehicle_fringe_test.cpp
  DEPS surround::lane surround::sim surround::detect)
# Issue 6's diagnosis of the vehicle mask on a synthetic drive (not a test; build it by name).
add_executable(lane_mask_diagnosis EXCLUDE_FROM_ALL tools/lane_mask_diagnosis.cpp)
target_link_libraries(lane_mask_diagnosis PRIVATE surround::lane surround::drive)

surround_test(tracking_test
  SOURCES assignment_test.cpp kalman_filter_test.cpp tracker_params_test.cpp multi_object_tracker_test.cpp
  DEPS surround::tracking)

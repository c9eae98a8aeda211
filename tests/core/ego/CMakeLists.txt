surround_test(ego_test SOURCES ego_motion_test.cpp ego_motion_estimator_test.cpp DEPS surround::ego)

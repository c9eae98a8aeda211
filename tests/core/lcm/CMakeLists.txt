surround_test(lcm_test
  SOURCES cost_terms_test.cpp recommender_test.cpp lcm_params_test.cpp pinned_outputs_test.cpp explain_test.cpp track_accelerations_test.cpp track_uncertainty_test.cpp quicker_preparation_test.cpp
  DEPS surround::lcm)

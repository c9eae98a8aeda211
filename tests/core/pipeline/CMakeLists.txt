surround_test(pipeline_test SOURCES pipeline_test.cpp integration_stage_test.cpp integration_scenario_test.cpp
  lane_mask_test.cpp
  DEPS surround::pipeline surround::sim)
# integration_stage_test drives the private stages directly (SharedState, make_*_stage).
target_include_directories(pipeline_test PRIVATE ${CMAKE_SOURCE_DIR}/core/pipeline/src)

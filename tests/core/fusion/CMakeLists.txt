surround_test(fusion_test
  SOURCES geometry_test.cpp vehicle_fusion_test.cpp fusion_params_test.cpp scenario_test.cpp
  DEPS surround::fusion surround::sim)

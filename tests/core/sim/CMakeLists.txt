surround_test(sim_test
  SOURCES
    road_test.cpp
    traffic_test.cpp
    simulator_test.cpp
  DEPS surround::sim)

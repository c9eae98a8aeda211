surround_test(dpdm_test
  SOURCES convex_quad_test.cpp markov_chain_test.cpp lane_geometry_test.cpp drivability_map_test.cpp
          dpdm_params_test.cpp
  DEPS surround::dpdm)

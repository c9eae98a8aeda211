surround_core_module(lcm_eval DEPS surround::sim surround::tracking surround::dpdm surround::lcm surround::ego ${OpenCV_LIBS})

surround_core_module(eval DEPS surround::common surround::tracking Eigen3::Eigen)

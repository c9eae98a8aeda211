surround_core_module(tracking DEPS surround::common surround::ego Eigen3::Eigen)

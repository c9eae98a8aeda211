surround_core_module(ego DEPS surround::common Eigen3::Eigen)

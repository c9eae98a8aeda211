surround_core_module(dpdm DEPS surround::common surround::ego Eigen3::Eigen)

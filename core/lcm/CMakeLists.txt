surround_core_module(lcm DEPS surround::dpdm surround::common Eigen3::Eigen)

surround_core_module(datasets DEPS surround::common surround::drive surround::eval surround::pipeline Eigen3::Eigen)

surround_core_module(camera DEPS surround::common Eigen3::Eigen ${OpenCV_LIBS})

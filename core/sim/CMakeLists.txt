surround_core_module(sim DEPS surround::common surround::camera surround::drive ${OpenCV_LIBS})

surround_core_module(hud DEPS surround::common surround::camera surround::drive ${OpenCV_LIBS})

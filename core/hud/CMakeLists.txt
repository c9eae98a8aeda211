surround_core_module(hud DEPS surround::common surround::camera surround::drive surround::fusion ${OpenCV_LIBS})

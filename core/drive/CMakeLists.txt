surround_core_module(drive DEPS surround::common surround::camera nlohmann_json::nlohmann_json ${OpenCV_LIBS})

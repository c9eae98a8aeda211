surround_core_module(lane DEPS surround::common surround::camera surround::drive ${OpenCV_LIBS})
target_link_libraries(surround_lane PRIVATE nlohmann_json::nlohmann_json)

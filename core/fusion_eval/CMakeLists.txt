surround_core_module(fusion_eval DEPS surround::pipeline surround::datasets surround::eval surround::drive ${OpenCV_LIBS})
target_link_libraries(surround_fusion_eval PRIVATE nlohmann_json::nlohmann_json)

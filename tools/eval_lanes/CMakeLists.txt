add_executable(surround-eval-lanes main.cpp)
target_link_libraries(surround-eval-lanes PRIVATE surround::lane surround::drive nlohmann_json::nlohmann_json)

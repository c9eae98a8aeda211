add_executable(surround-al main.cpp plots.cpp)
target_link_libraries(surround-al PRIVATE surround_cli surround::learn surround::detect surround::eval nlohmann_json::nlohmann_json ${OpenCV_LIBS})

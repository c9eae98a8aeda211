add_executable(surround-train-cascade main.cpp)
target_link_libraries(surround-train-cascade PRIVATE surround::detect surround_tool_common ${OpenCV_LIBS})

add_executable(surround-detect main.cpp)
target_link_libraries(surround-detect PRIVATE surround_tool_common surround::detect surround::eval ${OpenCV_LIBS})

add_executable(surround-calibrate main.cpp)
target_link_libraries(surround-calibrate PRIVATE surround::camera ${OpenCV_LIBS})

add_executable(surround-train-hog main.cpp)
target_link_libraries(surround-train-hog PRIVATE surround::detect surround::drive ${OpenCV_LIBS})

add_executable(surround-detect main.cpp)
target_link_libraries(surround-detect PRIVATE surround::detect surround::eval ${OpenCV_LIBS})

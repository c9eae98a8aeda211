# Every *_test.cpp in this folder goes into one test binary.
file(GLOB _detect_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
surround_test(detect_test SOURCES ${_detect_tests} DEPS surround::detect ${OpenCV_LIBS})

# Every *_test.cpp in this folder goes into one test binary.
file(GLOB _learn_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
surround_test(learn_test SOURCES ${_learn_tests} DEPS surround::learn nlohmann_json::nlohmann_json ${OpenCV_LIBS})
if(TARGET surround-al)
  add_dependencies(learn_test surround-al)
  target_compile_definitions(learn_test PRIVATE SURROUND_AL_BIN="$<TARGET_FILE:surround-al>")
endif()

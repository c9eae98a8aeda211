if(SURROUND_BUILD_SERVICE)
  add_executable(surround-eval-tracking main.cpp)
  target_link_libraries(surround-eval-tracking PRIVATE surround_client_common)
endif()

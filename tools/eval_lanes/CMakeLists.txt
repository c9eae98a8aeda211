add_executable(surround-eval-lanes main.cpp)
target_link_libraries(surround-eval-lanes PRIVATE surround::lane)

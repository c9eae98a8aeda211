add_executable(surround-eval-lcm main.cpp)
target_link_libraries(surround-eval-lcm PRIVATE surround::lcm_eval surround_cli)

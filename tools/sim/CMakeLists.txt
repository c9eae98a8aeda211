add_executable(surround-sim main.cpp)
target_link_libraries(surround-sim PRIVATE surround::sim surround_tool_common)

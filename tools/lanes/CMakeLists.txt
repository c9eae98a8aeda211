add_executable(surround-lanes main.cpp)
target_link_libraries(surround-lanes PRIVATE surround::lane surround::detect surround_tool_common)

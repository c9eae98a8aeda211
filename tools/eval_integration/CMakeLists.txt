add_executable(surround-eval-integration main.cpp)
target_link_libraries(surround-eval-integration PRIVATE surround::fusion_eval surround_tool_common surround_cli)

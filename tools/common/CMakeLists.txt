# Shared by the offline tools (surround-detect, surround-track, surround-eval-image-tracking, bench):
# the default model's location and the --frames LIST syntax.
add_library(surround_tool_common tool_support.cpp)
target_include_directories(surround_tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(surround_tool_common PUBLIC surround::common)
# Where the tools find the shipped default model when --model is absent (SURROUND_MODELS overrides).
target_compile_definitions(surround_tool_common PRIVATE SURROUND_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Recall vs FP/frame of detection alone, tracking alone and integrated tracking (seed Fig. 5.13,
# Tables 5.4-5.5). The plot helper is surround-al's (compiled in, not copied).
add_executable(surround-eval-image-tracking main.cpp ${CMAKE_SOURCE_DIR}/tools/al/plots.cpp)
target_include_directories(surround-eval-image-tracking PRIVATE ${CMAKE_SOURCE_DIR}/tools/al)
target_link_libraries(surround-eval-image-tracking PRIVATE surround_tool_common surround_cli surround::detect
                      surround::eval ${OpenCV_LIBS})

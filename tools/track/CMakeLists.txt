# The camera path (pipeline + interim integration), shared by surround-track and surround-bench-camera.
add_library(surround_camera_path camera_path.cpp)
target_include_directories(surround_camera_path PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(surround_camera_path PUBLIC surround::pipeline surround::track surround::lane ${OpenCV_LIBS})

add_executable(surround-track main.cpp)
target_link_libraries(surround-track PRIVATE surround_camera_path surround_tool_common surround_cli surround::eval
                      ${OpenCV_LIBS})

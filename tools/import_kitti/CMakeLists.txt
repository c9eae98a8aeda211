add_executable(surround-import-kitti main.cpp)
target_link_libraries(surround-import-kitti PRIVATE surround_cli surround::datasets)

add_executable(surround-import-video main.cpp)
target_link_libraries(surround-import-video PRIVATE surround_cli surround::drive)

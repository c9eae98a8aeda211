add_executable(surround-import-comma2k19 main.cpp)
target_link_libraries(surround-import-comma2k19 PRIVATE surround_cli surround::datasets)

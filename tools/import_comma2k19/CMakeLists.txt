# cli_args.cpp is plain C++ (no gRPC), compiled in so the tool builds without the service too.
add_executable(surround-import-comma2k19 main.cpp ${CMAKE_SOURCE_DIR}/client/common/cli_args.cpp)
target_include_directories(surround-import-comma2k19 PRIVATE ${CMAKE_SOURCE_DIR}/client/common)
target_link_libraries(surround-import-comma2k19 PRIVATE surround::datasets)

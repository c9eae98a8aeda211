# Benchmark programs (never timed unit tests): build/bin/surround-bench-*.
add_executable(surround-bench-stream stream_bench.cpp)
target_link_libraries(surround-bench-stream PRIVATE surround_server_lib surround_client_common ${OpenCV_LIBS})

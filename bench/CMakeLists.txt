# Benchmark programs (never timed unit tests): build/bin/surround-bench-*.
# Only the stream benchmark needs the gRPC service; the others build with SURROUND_BUILD_SERVICE=OFF.
if(SURROUND_BUILD_SERVICE)
  add_executable(surround-bench-stream stream_bench.cpp)
  target_link_libraries(surround-bench-stream PRIVATE surround_server_lib surround_client_common ${OpenCV_LIBS})
endif()

# Lane tracker per-stage timing over a real or synthetic video (plain CLI, prints ms/frame).
add_executable(surround-bench-lanes lane_bench.cpp)
target_link_libraries(surround-bench-lanes PRIVATE surround::lane ${OpenCV_LIBS})

# One full drivability-map + recommender update (Google Benchmark: BM_DpdmLcmUpdate).
find_package(benchmark REQUIRED)
add_executable(surround-bench-dpdm-lcm dpdm_lcm_bench.cpp)
target_link_libraries(surround-bench-dpdm-lcm PRIVATE surround::dpdm surround::lcm benchmark::benchmark)

# Vehicle detection ms/frame at 704x480, our HOG-SVM model and the peer Haar cascade (plain CLI).
add_executable(surround-bench-detect detect_bench.cpp)
target_link_libraries(surround-bench-detect PRIVATE surround::detect ${OpenCV_LIBS})

# The whole camera path per 704x480 frame (seed Table 5.7): decode, lanes, detection, image tracking,
# integration, mean and p95 per stage (plain CLI).
add_executable(surround-bench-camera camera_bench.cpp)
target_link_libraries(surround-bench-camera PRIVATE surround_camera_path surround_tool_common surround_cli ${OpenCV_LIBS})

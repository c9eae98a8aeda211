add_library(surround_client_common common/drive_frames.cpp common/results_io.cpp
            common/grpc_client.cpp common/track_evaluation.cpp)
target_include_directories(surround_client_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(surround_client_common PUBLIC surround_cli surround_convert surround::drive surround::camera
                      surround::eval nlohmann_json::nlohmann_json gRPC::grpc++ ${OpenCV_LIBS})

add_executable(surround-replay replay/main.cpp)
target_link_libraries(surround-replay PRIVATE surround_client_common Threads::Threads)

if(TARGET surround::hud)
  add_executable(surround-hud hud/main.cpp)
  target_link_libraries(surround-hud PRIVATE surround_client_common surround::hud)
endif()

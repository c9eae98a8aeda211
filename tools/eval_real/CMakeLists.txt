# cli_args.cpp is plain C++ (no gRPC), compiled in so the tool builds without the service too.
if(TARGET surround::hud)
  add_executable(surround-eval-real main.cpp ${CMAKE_SOURCE_DIR}/client/common/cli_args.cpp)
  target_include_directories(surround-eval-real PRIVATE ${CMAKE_SOURCE_DIR}/client/common)
  target_link_libraries(surround-eval-real PRIVATE surround::datasets surround::hud nlohmann_json::nlohmann_json)
endif()

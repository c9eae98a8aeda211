if(TARGET surround::hud)
  add_executable(surround-eval-real main.cpp)
  target_link_libraries(surround-eval-real PRIVATE surround_cli surround::datasets surround::hud nlohmann_json::nlohmann_json)
endif()

surround_test(sim_test
  SOURCES
    road_test.cpp
    traffic_test.cpp
    simulator_test.cpp
    sensors_test.cpp
    ground_truth_test.cpp
    camera_renderer_test.cpp
    drive_export_test.cpp
    image_box_test.cpp
    synthetic_crops_test.cpp
    render_diagnostics_test.cpp
  DEPS surround::sim surround::detect)

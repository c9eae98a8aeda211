# Lane and vehicle integration (seed 5.4.2-5.4.3) plus camera / radar-lidar track fusion.
# Plain Eigen + core types; no OpenCV needed.
surround_core_module(fusion DEPS surround::common surround::camera surround::track)

surround_core_module(common DEPS Eigen3::Eigen)
target_link_libraries(surround_common PRIVATE yaml-cpp)

# The library itself uses only Eigen (through surround::common); OpenCV core is linked so
# later slices (appearance cues) can use it without changing the module's link line.
find_package(OpenCV 4 REQUIRED COMPONENTS core)
surround_core_module(track DEPS surround::common ${OpenCV_LIBS})

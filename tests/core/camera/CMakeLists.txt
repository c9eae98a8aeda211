surround_test(camera_test SOURCES pinhole_camera_test.cpp DEPS surround::camera)

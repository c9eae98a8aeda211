surround_test(drive_test SOURCES drive_test.cpp DEPS surround::drive)

surround_test(drive_test SOURCES drive_test.cpp DEPS surround::drive)
surround_test(video_drive_test SOURCES video_drive_test.cpp DEPS surround::drive)

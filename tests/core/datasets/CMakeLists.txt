surround_test(datasets_test SOURCES kitti_tracking_test.cpp kitti_convert_test.cpp kitti_evaluation_test.cpp
              comma2k19_test.cpp write_drive_test.cpp real_data_test.cpp DEPS surround::datasets)

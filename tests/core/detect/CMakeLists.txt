surround_test(detect_test SOURCES vehicle_detector_test.cpp detection_metrics_test.cpp DEPS surround::detect ${OpenCV_LIBS})

surround_test(eval_test SOURCES tracking_metrics_test.cpp motchallenge_test.cpp DEPS surround::eval)

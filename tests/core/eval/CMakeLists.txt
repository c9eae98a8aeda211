surround_test(eval_test SOURCES tracking_metrics_test.cpp motchallenge_test.cpp clear_mot_test.cpp
              box_tracking_metrics_test.cpp DEPS surround::eval)

surround_test(fusion_eval_test SOURCES evaluation_test.cpp DEPS surround::fusion_eval)

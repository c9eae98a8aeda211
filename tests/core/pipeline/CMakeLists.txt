surround_test(pipeline_test SOURCES pipeline_test.cpp DEPS surround::pipeline)

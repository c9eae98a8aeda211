surround_test(common_test SOURCES status_test.cpp config_test.cpp DEPS surround::common)

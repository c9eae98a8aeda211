surround_test(server_test SOURCES server_test.cpp config_test.cpp convert_test.cpp DEPS surround_server_lib)

surround_test(cli_args_test SOURCES cli_args_test.cpp DEPS surround_cli)

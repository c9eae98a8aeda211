surround_test(e2e_test SOURCES synthetic_drive_e2e_test.cpp DEPS surround_server_lib surround_client_common surround::sim)

# The command-line contract, run against the real binaries.
add_test(NAME CliContract.ToolsWorkTogetherAndRejectBadInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract_test.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(CliContract.ToolsWorkTogetherAndRejectBadInput PROPERTIES TIMEOUT 300)

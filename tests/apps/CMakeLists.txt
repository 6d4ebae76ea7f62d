# Tests of the report and config domains and the CLI.
# The output-directory contract, full disks, signals, FIFOs: the `arclmi` executable as a user
# (and an attacker) would run it (README "Output directories").
arclmi_add_test(output_contract_test SOURCES output_contract_test.cpp LIBS arclmi_report
  nlohmann_json::nlohmann_json)
add_dependencies(output_contract_test arclmi)
arclmi_add_test(cli_numbers_test SOURCES cli_numbers_test.cpp)
add_dependencies(cli_numbers_test arclmi)

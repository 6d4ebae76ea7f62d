# Tests of the lmi domain.
arclmi_add_test(test_lmi_synthesis
  SOURCES test_manipulator.cpp test_synthesis.cpp test_synthesis_memo.cpp
  LIBS arclmi_lmi)

arclmi_add_test(test_lmi_polytope_file
  SOURCES test_polytope_file.cpp
  LIBS arclmi_config)

arclmi_add_test(test_lmi_design_cli
  SOURCES test_design_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_lmi_design_cli arclmi)

arclmi_add_test(yaml_view_test SOURCES yaml_view_test.cpp LIBS arclmi_config)

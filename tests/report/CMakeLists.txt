arclmi_add_test(report_test SOURCES report_test.cpp LIBS arclmi_report matio::matio)

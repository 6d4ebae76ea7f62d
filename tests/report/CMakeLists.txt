arclmi_add_test(report_test SOURCES report_test.cpp LIBS arclmi_report matio::matio)
# report.html: content, decimation, `arclmi report`, and rendering in headless Chromium
# (screenshots land in artefacts/ here).
arclmi_add_test(html_report_test SOURCES html_report_test.cpp LIBS arclmi_report)
add_dependencies(html_report_test arclmi)
target_compile_definitions(html_report_test PRIVATE
  ARCLMI_REPORT_ARTEFACT_DIR="${CMAKE_CURRENT_BINARY_DIR}/artefacts")
arclmi_add_test(gnuplot_test SOURCES gnuplot_test.cpp LIBS arclmi_report)

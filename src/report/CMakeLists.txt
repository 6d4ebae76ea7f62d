add_library(arclmi_report
  time_series_log.cpp
  output_directory.cpp
  input_file.cpp
  interrupt.cpp
  gnuplot.cpp
  mat_file.cpp
  html_page.cpp
  report_columns.cpp
  report_scene.cpp
  plot_data.cpp
  report_figures.cpp
  report_tables.cpp
  html_report.cpp
  campaign_report.cpp)
target_include_directories(arclmi_report PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_report PUBLIC nlohmann_json::nlohmann_json
  PRIVATE matio::headers ${CMAKE_DL_LIBS} arclmi_warnings)
target_compile_definitions(arclmi_report PRIVATE ARCLMI_MATIO_SONAME="${MATIO_SONAME}")
# report.html inlines Plotly: embed the npm packages' partial bundles into the library
# (cmake/EmbedFile.cmake): gl3d (scatter, scatter3d, mesh3d) for a run's report, cartesian
# (scatter, heatmap) for a campaign's.
include(EmbedFile)
arclmi_embed_text_file(TARGET arclmi_report FUNCTION PlotlyGl3dJs
  FILE "${PROJECT_SOURCE_DIR}/node_modules/plotly.js-gl3d-dist-min/plotly-gl3d.min.js"
  HINT "Install it with `npm ci` in ${PROJECT_SOURCE_DIR} (scripts/setup.sh does this).")
arclmi_embed_text_file(TARGET arclmi_report FUNCTION PlotlyCartesianJs
  FILE "${PROJECT_SOURCE_DIR}/node_modules/plotly.js-cartesian-dist-min/plotly-cartesian.min.js"
  HINT "Install it with `npm ci` in ${PROJECT_SOURCE_DIR} (scripts/setup.sh does this).")

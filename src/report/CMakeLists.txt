add_library(arclmi_report
  time_series_log.cpp
  output_directory.cpp
  gnuplot.cpp
  mat_file.cpp)
target_include_directories(arclmi_report PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_report PUBLIC nlohmann_json::nlohmann_json PRIVATE matio::matio arclmi_warnings)

add_executable(arclmi
  main.cpp
  cmd_design.cpp
  cmd_run.cpp
  cmd_compare.cpp
  cmd_campaign.cpp
  run_support.cpp
  cli_numbers.cpp
  cmd_wind.cpp
  cmd_report.cpp
  cmd_list.cpp)
target_link_libraries(arclmi PRIVATE
  CLI11::CLI11
  arclmi_campaign_runner arclmi_campaign
  arclmi_runner arclmi_mission_file arclmi_scenario arclmi_sim arclmi_arc_lmi arclmi_control arclmi_lmi arclmi_vehicle arclmi_env arclmi_guidance
  arclmi_config arclmi_report
  arclmi_warnings)

# Campaigns (issue 12). arclmi_campaign is the pure core: the campaign file, its expansion into
# runs, the seeds and draws, a run flown into its row, and the statistics of the rows.
add_library(arclmi_campaign STATIC
  random.cpp
  key_path.cpp
  campaign_file.cpp
  plan.cpp
  run_row.cpp
  statistics.cpp
  summary.cpp
  builtin_missions.cpp)
target_include_directories(arclmi_campaign PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_campaign
  PUBLIC arclmi_runner arclmi_mission_file arclmi_scenario arclmi_config yaml-cpp
         nlohmann_json::nlohmann_json
  PRIVATE Boost::boost arclmi_warnings)
include(EmbedFile)
foreach(mission package-delivery controller-comparison building-inspection)
  string(REPLACE "-" ";" words "${mission}")
  set(function "")
  foreach(w ${words})
    string(SUBSTRING "${w}" 0 1 first)
    string(TOUPPER "${first}" first)
    string(SUBSTRING "${w}" 1 -1 rest)
    string(APPEND function "${first}${rest}")
  endforeach()
  arclmi_embed_text_file(TARGET arclmi_campaign FUNCTION ${function}Yaml
    FILE "${PROJECT_SOURCE_DIR}/scenarios/${mission}.yaml"
    NAMESPACE arclmi::campaign::internal)
endforeach()

# The campaign's I/O edge: its directory (manifest, journals, runs.csv, campaign.json, kept
# runs), the worker processes, merging shards and replaying a run.
add_library(arclmi_campaign_runner STATIC
  campaign_run.cpp
  process_pool.cpp)
target_include_directories(arclmi_campaign_runner PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arclmi_campaign_runner
  PUBLIC arclmi_campaign arclmi_runner arclmi_mission_file arclmi_scenario arclmi_report
  PRIVATE arclmi_warnings)

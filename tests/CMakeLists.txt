include(GoogleTest)

# arclmi_add_test(NAME SOURCES... LIBS ...): one GoogleTest executable, its tests registered with CTest.
function(arclmi_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main arclmi_warnings)
  target_compile_definitions(${name} PRIVATE
    ARCLMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARCLMI_CLI_PATH="$<TARGET_FILE:arclmi>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(report)
add_subdirectory(config)
add_subdirectory(lmi)
add_subdirectory(vehicle)
add_subdirectory(allocation)
add_subdirectory(env)
add_subdirectory(sensors)
add_subdirectory(estimation)
add_subdirectory(guidance)
add_subdirectory(control)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(apps)
add_subdirectory(campaign)

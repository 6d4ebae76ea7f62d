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

# The layers of cmake/Layers.cmake on the sources: every #include within them, no clock and no
# file on the flight path (the link graph is checked at configure time).
add_test(NAME layers
  COMMAND ${CMAKE_COMMAND} -DARCLMI_ROOT=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
# The same check on a tree of violations (tests/layers/violations): it must name each of them.
add_test(NAME layers_check_fails_on_violations
  COMMAND ${CMAKE_COMMAND} -DARCLMI_ROOT=${PROJECT_SOURCE_DIR}/tests/layers/violations
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
string(CONCAT layer_violations "4 layer violation"
  ".*includes_upward.cpp:3: scenario is below the I/O edge but includes arclmi/report/gnuplot"
  ".*includes_upward.cpp:5: scenario \\(layer 4\\) includes arclmi/runner/"
  ".*reads_a_clock.cpp:3: the flight path \\(sim\\) includes <chrono>"
  ".*reads_a_clock.cpp:4: the flight path \\(sim\\) uses steady_clock")
set_tests_properties(layers_check_fails_on_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "${layer_violations}")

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

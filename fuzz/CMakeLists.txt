# libFuzzer targets (ARCLMI_BUILD_FUZZERS=ON, Clang only; scripts/fuzz.sh drives them).
# The code under test (the link closure of the fuzzer: arclmi_mission_file and every arclmi_* library
# below it) is compiled with -fsanitize=fuzzer-no-link,address,undefined; the fuzzer itself is
# linked with -fsanitize=fuzzer. Only the fuzzer and what it links are built by scripts/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARCLMI_BUILD_FUZZERS=ON needs Clang (libFuzzer); the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}. Configure a separate build directory "
    "with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang (as scripts/fuzz.sh does).")
endif()

# UB is fatal so libFuzzer stops on it and keeps the input.
set(ARCLMI_FUZZ_SANITIZERS address,undefined)
set(ARCLMI_FUZZ_COMPILE_FLAGS -fsanitize=fuzzer-no-link,${ARCLMI_FUZZ_SANITIZERS}
  -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

# Instrument every project library the fuzzer links (walks LINK_LIBRARIES recursively).
function(arclmi_fuzz_instrument target)
  get_property(done GLOBAL PROPERTY ARCLMI_FUZZ_INSTRUMENTED)
  if(NOT TARGET ${target} OR target IN_LIST done)
    return()
  endif()
  get_target_property(imported ${target} IMPORTED)
  get_target_property(type ${target} TYPE)
  if(imported OR NOT target MATCHES "^arclmi_" OR type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY ARCLMI_FUZZ_INSTRUMENTED ${target})
  target_compile_options(${target} PRIVATE ${ARCLMI_FUZZ_COMPILE_FLAGS})
  get_target_property(deps ${target} LINK_LIBRARIES)
  if(deps)
    foreach(dep IN LISTS deps)
      arclmi_fuzz_instrument(${dep})
    endforeach()
  endif()
endfunction()
arclmi_fuzz_instrument(arclmi_mission_file)

add_executable(mission_file_fuzzer mission_file_fuzzer.cpp)
target_link_libraries(mission_file_fuzzer PRIVATE arclmi_mission_file arclmi_warnings)
target_compile_options(mission_file_fuzzer PRIVATE ${ARCLMI_FUZZ_COMPILE_FLAGS})
target_link_options(mission_file_fuzzer PRIVATE -fsanitize=fuzzer,${ARCLMI_FUZZ_SANITIZERS})

# ctest --test-dir build-fuzz -L fuzz: a bounded run of scripts/fuzz.sh on this build directory.
set(ARCLMI_FUZZ_TEST_SECONDS 60 CACHE STRING "Seconds the CTest fuzz test runs the fuzzer")
add_test(NAME mission_file_fuzz
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${ARCLMI_FUZZ_TEST_SECONDS}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(mission_file_fuzz PROPERTIES LABELS fuzz
  ENVIRONMENT "ARCLMI_FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}"
  TIMEOUT 1800)

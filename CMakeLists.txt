cmake_minimum_required(VERSION 3.22)
project(arclmi VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARCLMI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ARCLMI_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ARCLMI_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (Clang only; scripts/fuzz.sh)" OFF)
set(ARCLMI_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address;undefined")

# Warnings for our own targets only (applied through arclmi_warnings).
add_library(arclmi_warnings INTERFACE)
target_compile_options(arclmi_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(ARCLMI_SANITIZE)
  string(REPLACE ";" "," _san "${ARCLMI_SANITIZE}")
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_san})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CSDP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)   # header-only: Boost.Odeint
# matio (MAT-file export) ships no CMake config: find it by hand.
find_path(MATIO_INCLUDE_DIR matio.h REQUIRED)
find_library(MATIO_LIBRARY matio REQUIRED)
add_library(matio::matio UNKNOWN IMPORTED)
set_target_properties(matio::matio PROPERTIES IMPORTED_LOCATION "${MATIO_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${MATIO_INCLUDE_DIR}")
# The report opens matio at run time, when a MAT file is written (src/report/mat_file.cpp): its
# headers and the soname of the library found (libmatio.so.11.0.1 -> libmatio.so.11).
add_library(matio::headers INTERFACE IMPORTED)
set_target_properties(matio::headers PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${MATIO_INCLUDE_DIR}")
file(REAL_PATH "${MATIO_LIBRARY}" MATIO_REAL_LIBRARY)
get_filename_component(MATIO_REAL_NAME "${MATIO_REAL_LIBRARY}" NAME)
string(REGEX MATCH "^lib[^.]+\\.so\\.[0-9]+" MATIO_SONAME "${MATIO_REAL_NAME}")
if(NOT MATIO_SONAME)
  message(FATAL_ERROR "matio: no soname (lib*.so.N) in ${MATIO_REAL_LIBRARY}")
endif()

add_subdirectory(src)
add_subdirectory(apps/arclmi)
# The layers (cmake/Layers.cmake, docs/architecture.md): a library linking its own or a higher
# layer fails the configure.
include(Layers)
arclmi_check_layer_links()

if(ARCLMI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(ARCLMI_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(ARCLMI_BUILD_FUZZERS)
  enable_testing()  # ctest --test-dir <build> -L fuzz
  add_subdirectory(fuzz)
endif()

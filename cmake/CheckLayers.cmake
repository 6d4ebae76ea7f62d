# cmake -DARCLMI_ROOT=<source dir> -P cmake/CheckLayers.cmake (the CTest `layers`)
# Checks the layers of cmake/Layers.cmake on the sources:
#   - every #include "arclmi/<folder>/..." of src/<f>/, include/arclmi/<f>/ and apps/ names a
#     folder of a lower layer than <f>, or <f> itself;
#   - below the I/O edge only the log's type of report/ is included (time_series_log.hpp);
#   - the flight-path folders include no clock, file or terminal header and call no clock.
# Prints every violation with its file and line; exits non-zero if there is one.
cmake_minimum_required(VERSION 3.20)
if(NOT ARCLMI_ROOT)
  message(FATAL_ERROR "usage: cmake -DARCLMI_ROOT=<source dir> -P CheckLayers.cmake")
endif()
include("${CMAKE_CURRENT_LIST_DIR}/Layers.cmake")

arclmi_layer_ranks()

set(forbidden_headers chrono ctime fstream filesystem iostream)
set(forbidden_calls clock_gettime steady_clock system_clock high_resolution_clock fopen
    "std::cout" "std::cerr" ofstream ifstream)

file(GLOB_RECURSE files RELATIVE "${ARCLMI_ROOT}"
     "${ARCLMI_ROOT}/src/*.cpp" "${ARCLMI_ROOT}/src/*.hpp"
     "${ARCLMI_ROOT}/include/arclmi/*.hpp" "${ARCLMI_ROOT}/apps/*.cpp" "${ARCLMI_ROOT}/apps/*.hpp")
set(violations "")
set(checked 0)
foreach(file IN LISTS files)
  if(file MATCHES "^apps/")
    set(f apps)
  elseif(file MATCHES "^src/([^/]+)/")
    set(f ${CMAKE_MATCH_1})
  elseif(file MATCHES "^include/arclmi/([^/]+)/")
    set(f ${CMAKE_MATCH_1})
  else()
    continue()
  endif()
  if(NOT DEFINED rank_${f})
    list(APPEND violations "${file}: folder ${f} is not in ARCLMI_LAYERS (cmake/Layers.cmake)")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  # One list element per line: a ';' or a bracket of the code would split or join elements.
  file(READ "${ARCLMI_ROOT}/${file}" content)
  string(REGEX REPLACE "[][;\\]" "_" content "${content}")
  string(REPLACE "\n" ";" lines "${content}")
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"arclmi/([^/\"]+)/([^\"]+)\"")
      set(g ${CMAKE_MATCH_1})
      set(header ${CMAKE_MATCH_2})
      if(NOT DEFINED rank_${g})
        list(APPEND violations "${file}:${n}: includes arclmi/${g}/, a folder not in ARCLMI_LAYERS")
      elseif(NOT g STREQUAL f AND NOT rank_${g} LESS rank_${f})
        list(APPEND violations
             "${file}:${n}: ${f} (layer ${rank_${f}}) includes arclmi/${g}/${header} (layer ${rank_${g}})")
      elseif(g STREQUAL "report" AND NOT f IN_LIST ARCLMI_IO_EDGE_FOLDERS
             AND NOT header IN_LIST ARCLMI_REPORT_PURE_HEADERS)
        list(APPEND violations
             "${file}:${n}: ${f} is below the I/O edge but includes arclmi/report/${header}")
      endif()
    endif()
    if(f IN_LIST ARCLMI_PURE_FOLDERS)
      foreach(h IN LISTS forbidden_headers)
        if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*<${h}>")
          list(APPEND violations "${file}:${n}: the flight path (${f}) includes <${h}>")
        endif()
      endforeach()
      string(REGEX REPLACE "//.*" "" code "${line}")
      foreach(c IN LISTS forbidden_calls)
        string(FIND "${code}" "${c}" at)
        if(NOT at EQUAL -1)
          list(APPEND violations "${file}:${n}: the flight path (${f}) uses ${c}")
        endif()
      endforeach()
    endif()
  endforeach()
endforeach()

list(LENGTH violations count)
if(count GREATER 0)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "${count} layer violation(s) (cmake/Layers.cmake, docs/architecture.md):\n  ${text}")
endif()
message(STATUS "layers: ${checked} files, every include within the layers of cmake/Layers.cmake")

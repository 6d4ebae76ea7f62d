# The layers of the source tree (docs/architecture.md). A folder of src/ (and its headers in
# include/arclmi/<folder>/) may include and link only folders of a lower layer, or its own.
# Checked twice:
#   - at configure time, the CMake link graph of the arclmi_* libraries (a library that links one
#     of its own or a higher layer fails the configure: arclmi_check_layer_links below);
#   - by the CTest `layers` (cmake/CheckLayers.cmake): every #include "arclmi/<folder>/..." of
#     src/, include/ and apps/, and the flight path's freedom from clocks and files.
#
# Each entry: "<rank> <folder>"; the libraries of a folder are the arclmi_* targets defined in
# src/<folder>/ and its subfolders.
set(ARCLMI_LAYERS
  "0 report"        # writers and readers of files (CSV, JSON, figures, staging); no domain
  "0 lmi"           # Lemma 2.1.1 synthesis
  "0 vehicle"       # parameters, the 6-DOF plant
  "0 env"           # wind, turbulence, gusts
  "0 guidance"      # trajectory generator, heading, waypoints
  "1 sensors"       # sensor models (on env's streams)
  "1 allocation"    # rotor allocation (on the vehicle's parameters)
  "1 control"       # the ARC channel, filters, attitude helpers
  "1 sim"           # integrators, plant step, the zero-order-hold loop
  "2 estimation"    # the navigation filter
  "3 controllers"   # the controller seam, every controller, the registry
  "3 config"        # file formats (vehicle, wind, sensors, polytope, YAML view)
  "4 scenario"      # the flights without I/O: FlyMission and its record, missions, manipulator
  "5 mission_file"  # the mission-file parser
  "5 runner"        # timing, staging, outputs, figures, reports of a run
  "6 campaign"      # campaigns: plan, rows, statistics, their directory and workers
  "7 apps")         # the command-line tool

# The flight path: no clock, no file, no terminal in these folders (the runner times and writes).
set(ARCLMI_PURE_FOLDERS vehicle env guidance sensors allocation control sim estimation controllers
    scenario)
# The headers of report/ that touch files (everything of report/ but the log's type): only the
# I/O edge (config, runner, campaign, apps and report itself) includes them.
set(ARCLMI_IO_EDGE_FOLDERS report config mission_file runner campaign apps)
set(ARCLMI_REPORT_PURE_HEADERS time_series_log.hpp)

# Sets rank_<folder> to the layer of every folder of ARCLMI_LAYERS (a macro: in the caller's scope).
macro(arclmi_layer_ranks)
  foreach(_entry IN LISTS ARCLMI_LAYERS)
    string(REPLACE " " ";" _pair "${_entry}")
    list(GET _pair 0 _rank)
    list(GET _pair 1 _folder)
    set(rank_${_folder} ${_rank})
  endforeach()
endmacro()

# Fails the configure if an arclmi_* library links a library of its own layer (another folder)
# or of a higher one. Call once, after every library is defined.
function(arclmi_check_layer_links)
  arclmi_layer_ranks()
  set(targets "")
  set(dirs "${PROJECT_SOURCE_DIR}/src")
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(t DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
    list(APPEND targets ${t})
    get_property(sub DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${sub})
  endwhile()
  foreach(t IN LISTS targets)
    get_target_property(src ${t} SOURCE_DIR)
    file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/src" "${src}")
    string(REGEX REPLACE "/.*" "" folder "${rel}")
    set(folder_${t} ${folder})
  endforeach()
  set(violations "")
  foreach(t IN LISTS targets)
    set(f ${folder_${t}})
    if(NOT DEFINED rank_${f})
      list(APPEND violations "${t} (src/${f}): folder not in ARCLMI_LAYERS (cmake/Layers.cmake)")
      continue()
    endif()
    get_target_property(deps ${t} LINK_LIBRARIES)
    if(NOT deps)
      continue()
    endif()
    foreach(d IN LISTS deps)
      if(NOT DEFINED folder_${d})
        continue()  # not one of ours (Eigen, yaml-cpp, arclmi_warnings, ...)
      endif()
      set(g ${folder_${d}})
      if(NOT g STREQUAL f AND NOT rank_${g} LESS rank_${f})
        list(APPEND violations
             "${t} (src/${f}, layer ${rank_${f}}) links ${d} (src/${g}, layer ${rank_${g}})")
      endif()
    endforeach()
  endforeach()
  if(violations)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "Layer violations (a library may link only lower layers, "
                        "cmake/Layers.cmake):\n  ${text}")
  endif()
endfunction()

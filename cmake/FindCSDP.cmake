# CSDP (Debian: libsdp-dev) ships no CMake or pkg-config file.
find_path(CSDP_INCLUDE_DIR csdp/declarations.h)
find_library(CSDP_LIBRARY sdp)
find_package(LAPACK REQUIRED)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CSDP DEFAULT_MSG CSDP_LIBRARY CSDP_INCLUDE_DIR)
if(CSDP_FOUND AND NOT TARGET CSDP::csdp)
  add_library(CSDP::csdp UNKNOWN IMPORTED)
  set_target_properties(CSDP::csdp PROPERTIES
    IMPORTED_LOCATION "${CSDP_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CSDP_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${LAPACK_LIBRARIES};m")
endif()
mark_as_advanced(CSDP_INCLUDE_DIR CSDP_LIBRARY)

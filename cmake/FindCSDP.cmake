# CSDP (Debian: libsdp-dev) ships no CMake or pkg-config file.
#
# Compile definitions: CSDP's headers change with -DNOSHORTS (CSDP < 6: 16-bit sparse
# indices unless set) and -DBIT64 (64-bit arithmetic in the ijtok() index macros). Debian's
# 6.2 headers declare the sparse indices as int unconditionally, so NOSHORTS no longer changes
# any layout, and BIT64 only affects macros expanded in our own code (no ABI effect). We set
# both, as CSDP's own Makefile does for 64-bit builds, so that ijtok() in our code computes in
# long and the headers mean the same thing with any CSDP version that still reads NOSHORTS.
# The Debian library is serial (no libgomp in its NEEDED list), so USEOPENMP is not set.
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
    INTERFACE_COMPILE_DEFINITIONS "NOSHORTS;BIT64"
    INTERFACE_LINK_LIBRARIES "${LAPACK_LIBRARIES};m")
endif()
mark_as_advanced(CSDP_INCLUDE_DIR CSDP_LIBRARY)

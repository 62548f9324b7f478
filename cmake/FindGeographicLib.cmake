# GeographicLib as the imported target GeographicLib::GeographicLib (the name
# of GeographicLib's own CMake package, which Debian does not ship): its
# package when there is one, else the library and its headers.
if(TARGET GeographicLib::GeographicLib)
  set(GeographicLib_FOUND TRUE)
  return()
endif()
find_package(GeographicLib CONFIG QUIET)
if(TARGET GeographicLib::GeographicLib)
  set(GeographicLib_FOUND TRUE)
  return()
endif()

find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Geocentric.hpp)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(GeographicLib
  REQUIRED_VARS GEOGRAPHICLIB_LIBRARY GEOGRAPHICLIB_INCLUDE_DIR)
if(GeographicLib_FOUND)
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GEOGRAPHICLIB_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${GEOGRAPHICLIB_INCLUDE_DIR}")
endif()

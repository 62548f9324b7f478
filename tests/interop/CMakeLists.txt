# A subscriber of a second DDS vendor, Cyclone DDS, built from radbias's
# IDL with Cyclone's idlc (Debian's cyclonedds-dev): the interop tests of
# tests/service/interop_test.cpp run it against radbias-service. Without
# Cyclone DDS on the machine there is no such test (deploy/install-deps.sh
# installs it).
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(STATUS "Cyclone DDS not found: no interop tests (apt-get install cyclonedds-dev)")
  return()
endif()
enable_language(C)
idlc_generate(TARGET radbias_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/radbias_types.idl)
add_executable(radbias_cyclone_subscriber cyclone_subscriber.c)
target_link_libraries(radbias_cyclone_subscriber PRIVATE radbias_cyclone_types CycloneDDS::ddsc m)

# A subscriber of a second DDS vendor, Cyclone DDS, built from radbias's
# IDL with Cyclone's idlc (Debian's cyclonedds-dev): the interop tests of
# tests/service/interop_test.cpp run it against radbias-service. Without
# Cyclone DDS on the machine there is no such test (deploy/install-deps.sh
# installs it).
#
# Beside it a gateway of the same vendor, from the same IDL: it publishes a
# plots CSV and a sites text file on radbias/sites and radbias/plots (or, in
# batches, radbias/plot_batches) with the QoS of deploy/radbias-qos.xml set
# through Cyclone's own API, paced at a rate in plots per second of wall
# clock, the sites before the first plot or a given delay after it, the
# file's time stamps or shifted to now. The cold-start tests of
# tests/service/cold_start_dds_test.cpp feed radbias-service with it from 150
# to 20,000 plots/s, as a foreign vendor's gateway would; with --adsb it also
# publishes an ADS-B CSV on radbias/adsb (tests/service/service_adsb_test.cpp).
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(STATUS "Cyclone DDS not found: no interop tests (apt-get install cyclonedds-dev)")
  return()
endif()
enable_language(C)
idlc_generate(TARGET radbias_cyclone_types FILES ${PROJECT_SOURCE_DIR}/idl/radbias_types.idl)
add_executable(radbias_cyclone_subscriber cyclone_subscriber.c)
target_link_libraries(radbias_cyclone_subscriber PRIVATE radbias_cyclone_types CycloneDDS::ddsc m)
add_executable(radbias_cyclone_gateway cyclone_gateway.c)
target_link_libraries(radbias_cyclone_gateway PRIVATE radbias_cyclone_types CycloneDDS::ddsc m)

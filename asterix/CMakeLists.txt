# radbias_asterix: EUROCONTROL ASTERIX CAT048/CAT034/CAT021 in and out (README.md):
# decoding, encoding, pcap/pcapng and raw files, live UDP multicast, and the
# conversion to the core's plots and ADS-B reports. No DDS, no logging.
find_package(PCAP REQUIRED)  # cmake/FindPCAP.cmake: its header; the library is
                             # loaded on first use (src/pcap_library.h)

add_library(radbias_asterix
  src/decoder.cpp
  src/time_of_day.cpp
  src/plots.cpp
  src/adsb_reports.cpp
  src/capture.cpp
  src/encoder.cpp
  src/pcap_writer.cpp
  src/pcap_library.cpp
  src/udp_receiver.cpp
  src/sensor_status.cpp
  src/radar_sites.cpp
)
target_include_directories(radbias_asterix PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(radbias_asterix PRIVATE
  $<TARGET_PROPERTY:PCAP::PCAP,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(radbias_asterix PUBLIC radbias_core PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(radbias_asterix PROPERTIES EXPORT_NAME asterix)
add_library(radbias::asterix ALIAS radbias_asterix)

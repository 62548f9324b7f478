# radbias_asterix: EUROCONTROL ASTERIX CAT048/CAT034/CAT021 in and out (README.md):
# decoding, encoding, pcap/pcapng and raw files, live UDP multicast, and the
# conversion to the core's plots and ADS-B reports. No DDS, no logging.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PCAP QUIET IMPORTED_TARGET libpcap)
endif()
if(TARGET PkgConfig::PCAP)
  set(RADBIAS_PCAP_LIBRARY PkgConfig::PCAP)
else()
  find_library(RADBIAS_PCAP_LIBRARY NAMES pcap REQUIRED)
endif()

add_library(radbias_asterix
  src/decoder.cpp
  src/time_of_day.cpp
  src/plots.cpp
  src/adsb_reports.cpp
  src/capture.cpp
  src/encoder.cpp
  src/pcap_writer.cpp
  src/udp_receiver.cpp
)
target_include_directories(radbias_asterix PUBLIC include)
target_link_libraries(radbias_asterix PUBLIC radbias_core PRIVATE ${RADBIAS_PCAP_LIBRARY})

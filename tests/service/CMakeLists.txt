# Tests of idl/, service/ and the DDS tools, end-to-end tests over real DDS
# on loopback included. They run from the source root, like the others.
function(radbias_service_test name)
  add_executable(${name} ${ARGN})
  radbias_test_optimisation(${name})
  target_link_libraries(${name} PRIVATE radbias_service_lib GTest::gtest_main)
  # tools/common/child_process.h: the child processes, as radbias-throughput runs them.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
  target_compile_definitions(${name} PRIVATE
    RADBIAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RADBIAS_SERVICE="$<TARGET_FILE:radbias-service>"
    RADBIAS_REPLAY="$<TARGET_FILE:radbias-replay>"
    RADBIAS_ECHO="$<TARGET_FILE:radbias-echo>")
  add_dependencies(${name} radbias-service radbias-replay radbias-echo)
  # Every wait inside is bounded; the timeout is the last line of defence
  # (national_test replays half a million plots and estimates them offline).
  set(timeout 120)
  set(serial FALSE)
  if(name STREQUAL "hosts_test")
    # A feed of 45 s with a cut, a heal and a kill in it.
    set(timeout 240)
  endif()
  if(name STREQUAL "throughput_cli_test")
    # 100,000 plots/s for the metrics: measured alone too.
    set(serial TRUE)
  endif()
  if(name STREQUAL "cold_start_dds_test")
    # Twelve cold starts of the service, one at a time on domain 84, the
    # longest (150 plots/s) about 30 s, the twelve under 3 minutes.
    set(serial TRUE)
  endif()
  if(name STREQUAL "national_test")
    set(timeout 600)
    # Half a million plots at full speed with 24 radars: alone, so that a
    # neighbour's load does not decide what it measures.
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${timeout} RUN_SERIAL ${serial})
endfunction()

file(GLOB service_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT TARGET radbias_cyclone_subscriber)
  list(FILTER service_tests EXCLUDE REGEX "/(interop|cold_start_dds)_test\\.cpp$")
endif()
foreach(src IN LISTS service_tests)
  get_filename_component(name ${src} NAME_WE)
  radbias_service_test(${name} ${src})
endforeach()

# throughput_cli_test runs radbias-throughput (tools/throughput/).
if(TARGET throughput_cli_test)
  target_compile_definitions(throughput_cli_test PRIVATE
    RADBIAS_THROUGHPUT="$<TARGET_FILE:radbias-throughput>")
  add_dependencies(throughput_cli_test radbias-throughput)
endif()

# tools_cli_test asks every program for --version and a usage error.
target_compile_definitions(tools_cli_test PRIVATE
  RADBIAS_GATEWAY="$<TARGET_FILE:radbias-gateway>"
  RADBIAS_THROUGHPUT="$<TARGET_FILE:radbias-throughput>"
  RADBIAS_CLI="$<TARGET_FILE:radbias>"
  RADBIAS_VERSION="${PROJECT_VERSION}")
add_dependencies(tools_cli_test radbias-gateway radbias-throughput radbias)

# gateway_end_to_end_test runs radbias-gateway (tools/gateway/), makes its
# capture with `radbias simulate --asterix` and sends it over multicast.
if(TARGET gateway_end_to_end_test)
  target_compile_definitions(gateway_end_to_end_test PRIVATE
    RADBIAS_GATEWAY="$<TARGET_FILE:radbias-gateway>"
    RADBIAS_CLI="$<TARGET_FILE:radbias>")
  target_link_libraries(gateway_end_to_end_test PRIVATE radbias_asterix)
  add_dependencies(gateway_end_to_end_test radbias-gateway radbias)
endif()

# service_adsb_test makes its capture with `radbias simulate --asterix` and
# sends it through radbias-gateway --pcap.
if(TARGET service_adsb_test)
  target_compile_definitions(service_adsb_test PRIVATE
    RADBIAS_GATEWAY="$<TARGET_FILE:radbias-gateway>"
    RADBIAS_CLI="$<TARGET_FILE:radbias>")
  add_dependencies(service_adsb_test radbias-gateway radbias)
  # And feeds the same scenario from a Cyclone DDS gateway where there is one.
  if(TARGET radbias_cyclone_gateway)
    target_compile_definitions(service_adsb_test PRIVATE
      RADBIAS_CYCLONE_GATEWAY="$<TARGET_FILE:radbias_cyclone_gateway>")
    add_dependencies(service_adsb_test radbias_cyclone_gateway)
  endif()
endif()

# hosts_test runs radbias-gateway on a capture of `radbias simulate
# --asterix`, in network namespaces of its own.
if(TARGET hosts_test)
  target_compile_definitions(hosts_test PRIVATE
    RADBIAS_GATEWAY="$<TARGET_FILE:radbias-gateway>"
    RADBIAS_CLI="$<TARGET_FILE:radbias>")
  add_dependencies(hosts_test radbias-gateway radbias)
endif()

# interop_test runs a Cyclone DDS subscriber (tests/interop/); without Cyclone
# DDS there is no such test.
if(TARGET interop_test)
  target_compile_definitions(interop_test PRIVATE
    RADBIAS_CYCLONE_SUBSCRIBER="$<TARGET_FILE:radbias_cyclone_subscriber>")
  add_dependencies(interop_test radbias_cyclone_subscriber)
endif()

# cold_start_dds_test feeds the service with a Cyclone DDS gateway
# (tests/interop/) from the plots of `radbias simulate`; without Cyclone DDS
# there is no such test.
if(TARGET cold_start_dds_test)
  target_compile_definitions(cold_start_dds_test PRIVATE
    RADBIAS_CYCLONE_GATEWAY="$<TARGET_FILE:radbias_cyclone_gateway>"
    RADBIAS_CLI="$<TARGET_FILE:radbias>")
  add_dependencies(cold_start_dds_test radbias_cyclone_gateway radbias)
endif()

# gateway_adsb_test runs radbias-gateway on a capture of CAT048 and CAT021
# that it writes with the asterix library.
if(TARGET gateway_adsb_test)
  target_compile_definitions(gateway_adsb_test PRIVATE
    RADBIAS_GATEWAY="$<TARGET_FILE:radbias-gateway>")
  target_link_libraries(gateway_adsb_test PRIVATE radbias_asterix)
  add_dependencies(gateway_adsb_test radbias-gateway)
endif()

# gateway_cat063_test runs radbias-gateway with --cat063-out and reads its
# CAT063 with the asterix library.
if(TARGET gateway_cat063_test)
  target_compile_definitions(gateway_cat063_test PRIVATE
    RADBIAS_GATEWAY="$<TARGET_FILE:radbias-gateway>")
  target_link_libraries(gateway_cat063_test PRIVATE radbias_asterix)
  add_dependencies(gateway_cat063_test radbias-gateway)
endif()

# service_channels_test makes its capture with `radbias simulate --asterix`,
# sends it through radbias-gateway --pcap, reads the gateway's CAT063 with
# the asterix library and the service's /metrics with cpp-httplib.
if(TARGET service_channels_test)
  target_compile_definitions(service_channels_test PRIVATE
    RADBIAS_GATEWAY="$<TARGET_FILE:radbias-gateway>"
    RADBIAS_CLI="$<TARGET_FILE:radbias>")
  target_link_libraries(service_channels_test PRIVATE radbias_asterix)
  add_dependencies(service_channels_test radbias-gateway radbias)
endif()

# metrics_test, national_test and live_view_test read /metrics (and the live
# view) with cpp-httplib's client.
foreach(name metrics_test national_test live_view_test service_channels_test)
  if(TARGET ${name})
    target_link_libraries(${name} PRIVATE PkgConfig::HTTPLIB)
  endif()
endforeach()

# live_view_test writes its screenshot of the page into the build tree
# (service/README.md, "Live view") and finds the page's files in its
# share/radbias.
if(TARGET live_view_test)
  target_compile_definitions(live_view_test PRIVATE
    RADBIAS_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    RADBIAS_BUILD_DIR="${PROJECT_BINARY_DIR}")
endif()

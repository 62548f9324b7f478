# What `cmake --install` puts under the prefix (GNUInstallDirs), and the
# radbias CMake package that a downstream project finds with
# find_package(radbias): the libraries as radbias::core, radbias::io,
# radbias::asterix and, with DDS, radbias::idl (README.md, "Install, package
# and use as a library"). Included by the top-level CMakeLists.txt.
include(CMakePackageConfigHelpers)

set(radbias_libraries radbias_core radbias_io radbias_asterix)
set(radbias_programs radbias)
if(RADBIAS_WITH_DDS)
  list(APPEND radbias_libraries radbias_idl_types radbias_idl)
  list(APPEND radbias_programs radbias-service radbias-replay radbias-echo radbias-gateway
    radbias-throughput)
endif()

install(TARGETS ${radbias_libraries} EXPORT radbiasTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${radbias_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(${CMAKE_CURRENT_LIST_DIR}/manpages.cmake)

# Public headers: include/radbias/*.h, radbias/io, radbias/asterix and,
# with DDS, radbias/idl with the types fastddsgen generated in this build.
install(DIRECTORY core/include/ core/io/include/ asterix/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(RADBIAS_WITH_DDS)
  install(DIRECTORY idl/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/generated/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
endif()

# share/radbias: the QoS profiles and the live view's page (where the
# programs look for them, bus.h), the example configurations and systemd
# units, the security material generator and its templates.
set(radbias_datadir ${CMAKE_INSTALL_DATADIR}/radbias)
install(FILES deploy/radbias-qos.xml deploy/radbias-service.yaml deploy/radbias-gateway.yaml
  deploy/radbias-service.service deploy/radbias-gateway.service
  DESTINATION ${radbias_datadir})
install(FILES deploy/standby/README.md deploy/standby/primary.yaml deploy/standby/standby.yaml
  DESTINATION ${radbias_datadir}/standby)
install(FILES deploy/discovery/README.md deploy/discovery/radbias-discovery.service
  DESTINATION ${radbias_datadir}/discovery)
install(FILES deploy/grafana/README.md deploy/grafana/radbias-dashboard.json
  DESTINATION ${radbias_datadir}/grafana)
install(FILES service/web/index.html service/web/live-view.js service/web/live-view.css
  DESTINATION ${radbias_datadir}/web)
install(PROGRAMS deploy/security/make-credentials.sh DESTINATION ${radbias_datadir}/security)
install(FILES deploy/security/README.md deploy/security/governance.xml.in
  deploy/security/permissions.xml.in DESTINATION ${radbias_datadir}/security)
install(FILES deploy/debian/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(RADBIAS_WITH_DDS)
  # The units where systemd looks under the prefix (/usr/lib/systemd/system
  # from the Debian package, /usr/local/lib/systemd/system by default), and
  # the configuration they name in SYSCONFDIR/radbias. SYSCONFDIR is decided
  # at install time, GNUInstallDirs' way: /etc for the prefix /usr (the
  # package), PREFIX/etc for any other. The units of deploy/ name the
  # package's paths (/usr/bin, /etc/radbias); installed, they name the
  # install's.
  install(CODE "
    set(radbias_bindir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
      set(radbias_sysconfdir /etc)
    else()
      set(radbias_sysconfdir \"\${CMAKE_INSTALL_PREFIX}/etc\")
    endif()
    # The configurations name their neighbours in /etc/radbias (the
    # gateway's sites file, the security material): installed, in the
    # install's.
    foreach(config radbias-service.yaml radbias-gateway.yaml)
      file(READ \"${PROJECT_SOURCE_DIR}/deploy/\${config}\" text)
      string(REPLACE \"/etc/radbias\" \"\${radbias_sysconfdir}/radbias\" text \"\${text}\")
      file(WRITE \"${PROJECT_BINARY_DIR}/etc/\${config}\" \"\${text}\")
    endforeach()
    file(INSTALL
      \"${PROJECT_BINARY_DIR}/etc/radbias-service.yaml\"
      \"${PROJECT_BINARY_DIR}/etc/radbias-gateway.yaml\"
      \"${PROJECT_SOURCE_DIR}/deploy/radbias-qos.xml\"
      DESTINATION \"\${radbias_sysconfdir}/radbias\")
    foreach(unit radbias-service.service radbias-gateway.service)
      file(READ \"${PROJECT_SOURCE_DIR}/deploy/\${unit}\" text)
      string(REPLACE \"/usr/bin/\" \"\${radbias_bindir}/\" text \"\${text}\")
      string(REPLACE \"/etc/radbias\" \"\${radbias_sysconfdir}/radbias\" text \"\${text}\")
      file(WRITE \"${PROJECT_BINARY_DIR}/systemd/\${unit}\" \"\${text}\")
    endforeach()
    file(INSTALL
      \"${PROJECT_BINARY_DIR}/systemd/radbias-service.service\"
      \"${PROJECT_BINARY_DIR}/systemd/radbias-gateway.service\"
      DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\")
  ")
endif()

# The CMake package: radbiasTargets.cmake, radbiasConfig.cmake (which finds
# the dependencies, with the find modules of cmake/ installed beside it) and
# its version file.
set(radbias_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/radbias)
install(EXPORT radbiasTargets NAMESPACE radbias:: DESTINATION ${radbias_cmakedir})
configure_package_config_file(cmake/radbiasConfig.cmake.in
  ${PROJECT_BINARY_DIR}/radbiasConfig.cmake INSTALL_DESTINATION ${radbias_cmakedir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/radbiasConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/radbiasConfig.cmake
  ${PROJECT_BINARY_DIR}/radbiasConfigVersion.cmake cmake/FindGeographicLib.cmake
  cmake/FindPCAP.cmake DESTINATION ${radbias_cmakedir})

# The Debian package (CPack): `cpack -G DEB` in the build directory, or the
# `package` target. It installs under /usr, the configuration in
# /etc/radbias (conffiles) and radbias-service.service, enabled and started
# by the maintainer scripts of deploy/debian/. Included by the top-level
# CMakeLists.txt after cmake/install.cmake.
set(RADBIAS_PACKAGE_MAINTAINER "radbias maintainers <radbias-maintainers@example.org>"
  CACHE STRING "Maintainer of the Debian package: Name <address>")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME radbias)
set(CPACK_PACKAGE_VENDOR "radbias")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "radar bias estimation for air-surveillance fusion centres")
# The extended description, below the summary; CPack indents it and turns
# the empty line into the " ." of Debian's format.
set(radbias_package_holds "the radbias command (simulate, estimate, decode ASTERIX,
Monte-Carlo)")
if(RADBIAS_WITH_DDS)
  string(APPEND radbias_package_holds ", radbias-service (the estimator over DDS, run by
systemd), radbias-gateway (ASTERIX to DDS), radbias-replay, radbias-echo and
radbias-throughput")
endif()
set(CPACK_PACKAGE_DESCRIPTION "From plots of the same aircraft seen by several radars, radbias estimates
each radar's systematic errors (range offset, range gain, azimuth offset,
optionally elevation and time offsets) by weighted least squares or maximum
likelihood, with the observability measure of each estimate.

The package holds ${radbias_package_holds}, and the static libraries with
their headers and CMake package (find_package(radbias)).")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${RADBIAS_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(radbias_debian_version "${PROJECT_VERSION}-${CPACK_DEBIAN_PACKAGE_RELEASE}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The runtime libraries' packages, from the programs' shared libraries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libpcap is loaded on first use (asterix/src/pcap_library.h), where
# shlibdeps cannot see it.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libpcap0.8")
# make-credentials.sh makes the DDS Security material with openssl.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS openssl)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
if(RADBIAS_WITH_DDS)
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/deploy/debian/conffiles ${PROJECT_SOURCE_DIR}/deploy/debian/postinst
    ${PROJECT_SOURCE_DIR}/deploy/debian/prerm ${PROJECT_SOURCE_DIR}/deploy/debian/postrm)
endif()

# The Debian changelog, compressed as Debian policy wants it (gzip -9n: no
# name, no time stamp, so the package is reproducible).
configure_file(deploy/debian/changelog.in ${PROJECT_BINARY_DIR}/debian/changelog.Debian @ONLY)
find_program(RADBIAS_GZIP gzip REQUIRED)
execute_process(
  COMMAND ${RADBIAS_GZIP} -9nf ${PROJECT_BINARY_DIR}/debian/changelog.Debian
  RESULT_VARIABLE gzip_result)
if(NOT gzip_result EQUAL 0)
  message(FATAL_ERROR "gzip of ${PROJECT_BINARY_DIR}/debian/changelog.Debian failed")
endif()
install(FILES ${PROJECT_BINARY_DIR}/debian/changelog.Debian.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The package is not uploaded to Debian: its changelog closes no bug.
install(FILES deploy/debian/lintian-overrides DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
  RENAME radbias)

include(CPack)

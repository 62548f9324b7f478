# The install and the Debian package, tested as a user meets them (each a
# CMake script run by ctest, with its scratch directory in the build):
#   Package.downstream: `cmake --install` to a temporary prefix, then the
#     project of tests/downstream/ found against it with find_package(radbias),
#     built, run on the sample, its range offsets checked against `radbias
#     estimate`'s;
#   Package.deb: cpack -G DEB, lintian without errors, and the package's
#     programs, extracted, run: the estimate on the sample, and (with DDS)
#     the QoS profiles found in the extracted share/radbias.
# Both install this build: they take turns (RESOURCE_LOCK).
add_test(NAME Package.downstream
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/downstream
    -DCLI=$<TARGET_FILE:radbias>
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream_test.cmake)
set_tests_properties(Package.downstream PROPERTIES
  TIMEOUT 600 RESOURCE_LOCK radbias_install LABELS package)

find_program(RADBIAS_LINTIAN lintian)
find_program(RADBIAS_DPKG_DEB dpkg-deb)
if(NOT RADBIAS_LINTIAN OR NOT RADBIAS_DPKG_DEB)
  message(STATUS "Package.deb: off (needs lintian and dpkg-deb; deploy/install-deps.sh "
    "installs lintian)")
  return()
endif()
add_test(NAME Package.deb
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/deb
    -DLINTIAN=${RADBIAS_LINTIAN}
    -DDPKG_DEB=${RADBIAS_DPKG_DEB}
    -DWITH_DDS=${RADBIAS_WITH_DDS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.cmake)
set_tests_properties(Package.deb PROPERTIES
  TIMEOUT 900 RESOURCE_LOCK radbias_install LABELS package)

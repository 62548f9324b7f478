# Package.deb (CMakeLists.txt here): builds the Debian package of BUILD_DIR
# with cpack into SCRATCH, fails on any lintian error, extracts it with
# dpkg-deb into an empty directory and runs what it holds from there: radbias
# estimate on the sample, and (WITH_DDS) radbias-replay and radbias-service,
# which must name the QoS profiles of the extracted usr/share/radbias. No
# file in it may carry a path of the source or build tree.
# Arguments: BUILD_DIR SOURCE_DIR SCRATCH LINTIAN DPKG_DEB WITH_DDS.

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result}):\n${out}\n${err}")
  endif()
  set(run_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH})
get_filename_component(cmake_bin ${CMAKE_COMMAND} DIRECTORY)

run("cpack" ${cmake_bin}/cpack -G DEB --config ${BUILD_DIR}/CPackConfig.cmake
  -B ${SCRATCH}/package)
file(GLOB debs ${SCRATCH}/package/*.deb)
list(LENGTH debs deb_count)
if(NOT deb_count EQUAL 1)
  message(FATAL_ERROR "cpack made ${deb_count} packages (${debs}), expected one")
endif()
file(SIZE ${debs} deb_bytes)
math(EXPR deb_kib "${deb_bytes} / 1024")
message(STATUS "${debs}: ${deb_kib} KiB")
run("dpkg-deb --info" ${DPKG_DEB} --info ${debs})
message(STATUS "${run_output}")

# lintian: warnings are reported, errors fail.
execute_process(COMMAND ${LINTIAN} --tag-display-limit 0 ${debs}
  RESULT_VARIABLE lintian_result OUTPUT_VARIABLE lintian_out ERROR_VARIABLE lintian_err)
message(STATUS "lintian (${lintian_result}):\n${lintian_out}${lintian_err}")
if(lintian_out MATCHES "(^|\n)E: ")
  message(FATAL_ERROR "lintian reports errors")
endif()

set(root ${SCRATCH}/root)
run("dpkg-deb -x" ${DPKG_DEB} -x ${debs} ${root})
file(REAL_PATH ${root} root)

set(programs radbias)
if(WITH_DDS)
  list(APPEND programs radbias-service radbias-replay radbias-echo radbias-gateway
    radbias-throughput)
endif()
string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" source_pattern "${SOURCE_DIR}")
file(REAL_PATH ${BUILD_DIR} build_real)
string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" build_pattern "${build_real}")
foreach(program IN LISTS programs)
  if(NOT EXISTS ${root}/usr/bin/${program})
    message(FATAL_ERROR "the package has no /usr/bin/${program}")
  endif()
endforeach()
# Every file but the compressed ones: programs, libraries, headers, the
# CMake package, configuration, units.
file(GLOB_RECURSE packaged LIST_DIRECTORIES false ${root}/*)
foreach(file IN LISTS packaged)
  if(file MATCHES "\\.gz$")
    continue()
  endif()
  file(STRINGS ${file} tree_paths REGEX "${source_pattern}|${build_pattern}")
  if(tree_paths)
    message(FATAL_ERROR "${file} carries paths of the build: ${tree_paths}")
  endif()
endforeach()

run("the package's radbias estimate" ${root}/usr/bin/radbias estimate
  --sites ${SOURCE_DIR}/samples/paper-two-radar/sites.yaml
  --plots ${SOURCE_DIR}/samples/paper-two-radar/plots.csv --table)
message(STATUS "radbias estimate:\n${run_output}")
if(NOT run_output MATCHES "\n1 +[0-9.]+ ")
  message(FATAL_ERROR "radbias estimate printed no estimate of radar 1")
endif()

if(NOT WITH_DDS)
  return()
endif()
foreach(file etc/radbias/radbias-service.yaml etc/radbias/radbias-qos.xml
    usr/lib/systemd/system/radbias-service.service usr/share/radbias/radbias-qos.xml
    usr/share/radbias/web/index.html usr/share/radbias/web/live-view.js
    usr/share/doc/radbias/copyright usr/share/doc/radbias/changelog.Debian.gz)
  if(NOT EXISTS ${root}/${file})
    message(FATAL_ERROR "the package has no /${file}")
  endif()
endforeach()
file(STRINGS ${root}/usr/lib/systemd/system/radbias-service.service exec_start
  REGEX "^ExecStart=")
if(NOT exec_start STREQUAL
    "ExecStart=/usr/bin/radbias-service --config /etc/radbias/radbias-service.yaml")
  message(FATAL_ERROR "radbias-service.service: ${exec_start}")
endif()

# Unless told, the programs load the QoS profiles found above their
# executable: here the extracted usr/share/radbias. A profile that is not
# there makes them fail, naming the file.
# (The service checks the profile when it reads its configuration, replay
# when it joins: both name the profile and the file.)
set(expected "${root}/usr/share/radbias/radbias-qos.xml")
file(WRITE ${SCRATCH}/service.yaml "domain_id: 231\nparticipant_profile: radbias_none\n")
foreach(command
    "radbias-replay;--scenario;${SOURCE_DIR}/scenarios/paper-two-radar.yaml;--domain;231;--participant-profile;radbias_none"
    "radbias-service;--config;${SCRATCH}/service.yaml")
  list(POP_FRONT command program)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=RADBIAS_QOS_FILE
      ${root}/usr/bin/${program} ${command}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  string(FIND "${out}${err}" "${expected}" at)
  string(FIND "${out}${err}" "no participant profile 'radbias_none'" named)
  if(result EQUAL 0 OR at EQUAL -1 OR named EQUAL -1)
    message(FATAL_ERROR "${program} (${result}) did not name ${root}/usr/share/radbias's "
      "QoS file:\n${out}${err}")
  endif()
  message(STATUS "${program}: ${out}${err}")
endforeach()

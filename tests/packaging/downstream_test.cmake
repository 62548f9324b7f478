# Package.downstream (CMakeLists.txt here): installs BUILD_DIR to a prefix in
# SCRATCH, builds tests/downstream/ against it with find_package(radbias),
# runs it on samples/paper-two-radar and checks each radar's range offset
# against `radbias estimate` (CLI) on the same files, to 0.01 m.
# Arguments: BUILD_DIR SOURCE_DIR SCRATCH CLI GENERATOR CXX [LAUNCHER].

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# A decimal number (no exponent) as an integer of millimetres.
function(to_mm text out_var)
  if(NOT text MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "not a plain decimal number: '${text}'")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  string(SUBSTRING "${CMAKE_MATCH_4}000" 0 3 fraction)
  math(EXPR mm "${sign}(${whole} * 1000 + 1${fraction} - 1000)")
  set(${out_var} ${mm} PARENT_SCOPE)
endfunction()

set(prefix ${SCRATCH}/prefix)
set(sites ${SOURCE_DIR}/samples/paper-two-radar/sites.yaml)
set(plots ${SOURCE_DIR}/samples/paper-two-radar/plots.csv)
file(REMOVE_RECURSE ${SCRATCH})

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file include/radbias/estimator.h include/radbias/online_estimator.h
             include/radbias/io/plots_csv.h)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()
# The internals (core/internal/radbias/) stay out of the public surface.
file(GLOB internal_headers RELATIVE ${SOURCE_DIR}/core/internal ${SOURCE_DIR}/core/internal/radbias/*.h)
foreach(file IN LISTS internal_headers)
  if(EXISTS ${prefix}/include/${file})
    message(FATAL_ERROR "the install has the internal header include/${file}")
  endif()
endforeach()
# With DDS, the configurations in PREFIX/etc/radbias name their
# neighbours there, not in /etc/radbias.
if(EXISTS ${prefix}/etc/radbias/radbias-gateway.yaml)
  file(READ ${prefix}/etc/radbias/radbias-gateway.yaml gateway_yaml)
  string(FIND "${gateway_yaml}" "sites: ${prefix}/etc/radbias/sites.yaml" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the installed radbias-gateway.yaml does not name "
                        "${prefix}/etc/radbias/sites.yaml:\n${gateway_yaml}")
  endif()
endif()

set(configure_args -S ${SOURCE_DIR}/tests/downstream -B ${SCRATCH}/build -G ${GENERATOR}
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring tests/downstream" ${CMAKE_COMMAND} ${configure_args})
# It must have found the install, not anything else.
file(STRINGS ${SCRATCH}/build/CMakeCache.txt found REGEX "^radbias_DIR:")
string(FIND "${found}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "find_package(radbias) found ${found}, not the install in ${prefix}")
endif()
run("building tests/downstream" ${CMAKE_COMMAND} --build ${SCRATCH}/build)

run("estimate_sample" ${SCRATCH}/build/estimate_sample ${sites} ${plots})
set(library_output "${run_output}")
message(STATUS "estimate_sample:\n${library_output}")
run("radbias estimate" ${CLI} estimate --sites ${sites} --plots ${plots})
set(json "${run_output}")

string(JSON radar_count LENGTH "${json}" radars)
if(NOT radar_count EQUAL 2)
  message(FATAL_ERROR "radbias estimate gave ${radar_count} radars, expected 2")
endif()
math(EXPR last "${radar_count} - 1")
foreach(i RANGE ${last})
  string(JSON id GET "${json}" radars ${i} id)
  string(JSON cli_drb GET "${json}" radars ${i} range_offset_m)
  if(NOT library_output MATCHES "radar ${id} range_offset_m ([-0-9.]+) ")
    message(FATAL_ERROR "estimate_sample printed no range offset of radar ${id}")
  endif()
  set(library_drb ${CMAKE_MATCH_1})
  to_mm(${cli_drb} cli_mm)
  to_mm(${library_drb} library_mm)
  math(EXPR difference "${cli_mm} - ${library_mm}")
  if(difference GREATER 10 OR difference LESS -10)
    message(FATAL_ERROR "radar ${id}: the library's range offset ${library_drb} m is not "
      "radbias estimate's ${cli_drb} m")
  endif()
  message(STATUS "radar ${id}: range offset ${library_drb} m (radbias estimate: ${cli_drb} m)")
endforeach()

# Manual pages of the installed programs, made from their --help by
# help2man (deploy/install-deps.sh installs it) into <build>/man and
# installed to share/man/man1. Without help2man there are none. Included by
# cmake/install.cmake with the list of programs.
find_program(RADBIAS_HELP2MAN help2man)
if(NOT RADBIAS_HELP2MAN)
  message(STATUS "Manual pages: off (no help2man; deploy/install-deps.sh installs it)")
  return()
endif()
find_program(RADBIAS_GZIP gzip REQUIRED)

set(radbias_whatis "estimate, simulate and decode radar biases from multi-radar plots")
set(radbias-service_whatis "radar bias estimator service over DDS")
set(radbias-replay_whatis "publish recorded or simulated radar plots on DDS")
set(radbias-echo_whatis "print the radar bias estimates and status published on DDS")
set(radbias-gateway_whatis "ASTERIX radar plots to DDS")
set(radbias-throughput_whatis "end-to-end throughput of radbias-service over DDS")

set(man_pages "")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/man)
foreach(program IN LISTS radbias_programs)
  set(page ${PROJECT_BINARY_DIR}/man/${program}.1)
  # Run by name from PATH, so that the page shows no path of the build.
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${CMAKE_COMMAND} -E env "PATH=$<TARGET_FILE_DIR:${program}>:/usr/bin:/bin"
      ${RADBIAS_HELP2MAN} --no-info --no-discard-stderr --version-string=${PROJECT_VERSION}
      "--name=${${program}_whatis}" --output=${page} ${program}
    COMMAND ${RADBIAS_GZIP} -9nf ${page}
    DEPENDS ${program}
    COMMENT "help2man: ${program}.1"
    VERBATIM)
  list(APPEND man_pages ${page}.gz)
endforeach()
add_custom_target(radbias_man_pages ALL DEPENDS ${man_pages})
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The DDS types of radbias, generated from radbias_types.idl by fastddsgen at
# build time (nothing generated is committed), and the conversion between them
# and the core types.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(radbias_idl_file ${CMAKE_CURRENT_SOURCE_DIR}/radbias_types.idl)
set(radbias_idl_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/radbias/idl)
# fastddsgen 2.3 writes only into an existing directory.
file(MAKE_DIRECTORY ${radbias_idl_gen_dir})
set(radbias_idl_gen_sources
  ${radbias_idl_gen_dir}/radbias_types.cxx
  ${radbias_idl_gen_dir}/radbias_typesPubSubTypes.cxx)
set(radbias_idl_gen_headers
  ${radbias_idl_gen_dir}/radbias_types.h
  ${radbias_idl_gen_dir}/radbias_typesPubSubTypes.h)
add_custom_command(
  OUTPUT ${radbias_idl_gen_sources} ${radbias_idl_gen_headers}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${radbias_idl_gen_dir} ${radbias_idl_file}
  DEPENDS ${radbias_idl_file}
  COMMENT "fastddsgen: generating the DDS types of radbias_types.idl"
  VERBATIM)

# The generated code is not ours to fix: its warnings are silenced for this
# target only, and its headers are SYSTEM headers for everyone who includes them.
add_library(radbias_idl_types STATIC ${radbias_idl_gen_sources} ${radbias_idl_gen_headers})
target_include_directories(radbias_idl_types SYSTEM PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(radbias_idl_types PUBLIC fastrtps fastcdr)
target_compile_options(radbias_idl_types PRIVATE -w)
set_target_properties(radbias_idl_types PROPERTIES EXPORT_NAME idl_types)
add_library(radbias::idl_types ALIAS radbias_idl_types)

# Conversions between the wire and the core, the measurement epoch, the plot
# correction for subscribers, and the DDS entities every program shares.
add_library(radbias_idl
  src/wire.cpp
  src/bus.cpp)
target_include_directories(radbias_idl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(radbias_idl PUBLIC radbias_core radbias_idl_types)
set_target_properties(radbias_idl PROPERTIES EXPORT_NAME idl)
add_library(radbias::idl ALIAS radbias_idl)

# No path is compiled in: a program finds its QoS profiles in the nearest
# share/radbias above its executable (bus.h, qos_file_of). Installed, that is
# <prefix>/share/radbias; in this build tree it is <build>/share/radbias,
# where this link to the source tree's file is made.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/radbias)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/deploy/radbias-qos.xml
  ${PROJECT_BINARY_DIR}/share/radbias/radbias-qos.xml COPY_ON_ERROR SYMBOLIC)

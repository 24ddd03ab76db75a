# DDS: the IDL topics (comms/idl/), compiled by Cyclone's idlc into C, and small RAII C++
# types over the Cyclone C API.

# idlc's generated C is not the project's code: it builds in its own target, without the
# project's -Werror warnings, and its headers are included as system headers.
idlc_generate(TARGET aeroworks_dds_idl
  FILES "${PROJECT_SOURCE_DIR}/comms/idl/aeroworks_topics.idl"
  WARNINGS no-implicit-extensibility)
get_target_property(aw_dds_idl_sources aeroworks_dds_idl INTERFACE_SOURCES)
add_library(aeroworks_dds_types STATIC ${aw_dds_idl_sources})
add_dependencies(aeroworks_dds_types aeroworks_dds_idl_generate)
target_include_directories(aeroworks_dds_types SYSTEM PUBLIC "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(aeroworks_dds_types PUBLIC CycloneDDS::ddsc)

# Where Debian's Cyclone DDS keeps its DDS Security plugins (auth, access control, crypto).
find_library(AW_DDS_SECURITY_AUTH dds_security_auth
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian)
if(AW_DDS_SECURITY_AUTH)
  get_filename_component(aw_dds_security_dir "${AW_DDS_SECURITY_AUTH}" DIRECTORY)
else()
  message(WARNING "DDS Security plugins not found: secured domains will fail to start")
  set(aw_dds_security_dir "")
endif()

aw_add_library(comms_dds
  SOURCES check.cpp qos.cpp participant.cpp input_validation.cpp security.cpp cyclone_log.cpp
  DEPS aeroworks::common aeroworks_dds_types CycloneDDS::ddsc)
target_compile_definitions(aeroworks_comms_dds PRIVATE
  AW_DDS_SECURITY_DIR="${aw_dds_security_dir}")

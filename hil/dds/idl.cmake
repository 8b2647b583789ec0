# The ROS 2-compatible wire types: idlc turns each IDL file into a .c/.h pair (type descriptor,
# struct, serialiser ops) under the build tree, at the same relative path as the IDL
# (geometry_msgs/msg/WrenchStamped.h), which is also how the generated files include each other.
# idlc_generate makes an INTERFACE library whose sources would be compiled again into every target
# linking it (duplicate definitions); so its sources go into moth_hil_dds once, and only the
# include directory is passed on.
set(_moth_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/dds/idl)
file(GLOB_RECURSE _moth_idl_files CONFIGURE_DEPENDS ${_moth_idl_dir}/*.idl)
idlc_generate(TARGET moth_hil_dds_idl FILES ${_moth_idl_files} BASE_DIR ${_moth_idl_dir}
              INCLUDES ${_moth_idl_dir} WARNINGS no-implicit-extensibility)
get_target_property(_moth_idl_sources moth_hil_dds_idl INTERFACE_SOURCES)
target_sources(moth_hil_dds PRIVATE ${_moth_idl_sources})
target_include_directories(moth_hil_dds PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(moth_hil_dds moth_hil_dds_idl_generate)

# The default configuration files, compiled in (embedded_config.h). configure_file re-runs when
# either file changes.
file(READ ${PROJECT_SOURCE_DIR}/config/dds/loopback.xml MOTH_DDS_LOOPBACK_XML)
file(READ ${PROJECT_SOURCE_DIR}/config/dds/topics.yaml MOTH_DDS_TOPICS_YAML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/dds/embedded_config.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/hil_dds_embedded_config.cc @ONLY)
target_sources(moth_hil_dds PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/hil_dds_embedded_config.cc)
# The publication table is read with hil/config; the operator input is the space HIL's slot type.
target_link_libraries(moth_hil_dds PUBLIC moth_hil_config moth_hil_space)

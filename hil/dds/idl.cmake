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

# Embeds every .msg file under the roots below into msg_table.cc (tools/record/msg_table.h).
# Editing a .msg file re-runs the configure step (CMAKE_CONFIGURE_DEPENDS), so the table follows.
set(_moth_msg_roots ${CMAKE_CURRENT_SOURCE_DIR}/record/msg ${PROJECT_SOURCE_DIR}/hil/dds/msg)
set(MOTH_MSG_ENTRIES "")
foreach(_root IN LISTS _moth_msg_roots)
  file(GLOB_RECURSE _msgs CONFIGURE_DEPENDS ${_root}/*.msg)
  list(SORT _msgs)
  foreach(_msg IN LISTS _msgs)
    file(RELATIVE_PATH _rel ${_root} ${_msg})
    string(REGEX REPLACE "\\.msg$" "" _name ${_rel})
    file(READ ${_msg} _text)
    string(APPEND MOTH_MSG_ENTRIES "      {\"${_name}\", R\"moth_msg(${_text})moth_msg\"},\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_msg})
  endforeach()
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/record/msg_table.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/record/msg_table.cc @ONLY)
set(MOTH_MSG_TABLE_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/record/msg_table.cc)

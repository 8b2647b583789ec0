# Tests mirror the source tree. Every folder below tests/ with a CMakeLists.txt is added, so a
# new subsystem's tests never touch a shared list. Labels: unit, integration, vcan, slow, and
# threaded (the test starts threads of its own or runs the executive: the ThreadSanitizer job).
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test binary links the counting allocation hook and common/alloc_hook_check.cc, a global
# environment that fails the binary if the hook is missing or does not count (compiled once).
add_library(moth_test_alloc_check OBJECT common/alloc_hook_check.cc)
target_link_libraries(moth_test_alloc_check PRIVATE moth_rt_core GTest::gtest)

# The tests labelled vcan need real SocketCAN: tools/test runs them inside tools/vcan-run (User-
# Mode Linux, or QEMU where UML cannot boot, as on hosts whose CPUs have AMX). OFF builds them
# without registering them (a machine that can run neither VM).
option(MOTH_VCAN_TESTS "Register the vcan-labelled tests (need tools/vcan-run or a host with vcan)"
       ON)

# moth_add_test(NAME SOURCES a.cc b.cc LIBS moth_control LABELS unit [TIMEOUT s] [BUILD_ONLY])
#   BUILD_ONLY: build the program but do not register its tests with ctest.
function(moth_add_test name)
  cmake_parse_arguments(ARG "BUILD_ONLY" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:moth_test_alloc_check>
                 $<TARGET_OBJECTS:moth_alloc_hook>)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} moth_rt_core GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE MOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MOTH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One build target per label (moth_tests_unit, moth_tests_threaded, ...), so a sanitizer job
  # builds only the test programs it runs (tools/sanitize).
  foreach(_label IN LISTS ARG_LABELS)
    if(NOT TARGET moth_tests_${_label})
      add_custom_target(moth_tests_${_label})
    endif()
    add_dependencies(moth_tests_${_label} ${name})
  endforeach()
  if(ARG_BUILD_ONLY)
    return()
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 120)
  # Labels are set by a file of our own that ctest reads after the discovered tests: passed
  # through gtest_discover_tests' PROPERTIES, a list of labels is flattened and every label after
  # the first becomes a property name of its own (CMake 3.25).
  set(_labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${_labels_file}
       "if(DEFINED ${name}_TESTS)\n"
       "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_labels_file})
endfunction()

file(GLOB_RECURSE _test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT _test_lists)
# -DMOTH_TEST_FILTER=<regex> adds only the test folders whose path matches (e.g. "rt/|hil/").
set(MOTH_TEST_FILTER "" CACHE STRING "Regex: add only the test folders matching it")
if(MOTH_TEST_FILTER)
  list(FILTER _test_lists INCLUDE REGEX "${MOTH_TEST_FILTER}")
endif()
foreach(_list IN LISTS _test_lists)
  get_filename_component(_dir ${_list} DIRECTORY)
  add_subdirectory(${_dir})
endforeach()

cmake_minimum_required(VERSION 3.25)
project(moth VERSION 0.1.0 LANGUAGES C CXX)

# moth: hardware-in-the-loop real-time executive. Layers (dependencies point down only):
#   rt <- drivers <- control <- plant <- hil <- tools   (plant uses control/math and control/rbd only;
#   tests/layering checks it)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(MOTH_WERROR "Treat warnings as errors" OFF)
option(MOTH_BUILD_TESTS "Build the test suite" ON)
option(MOTH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(MOTH_SANITIZE "" CACHE STRING "Sanitizers: '', 'address;undefined' or 'thread'")
option(MOTH_CCACHE "Compile through ccache when it is installed (developer machines)" ON)
if(MOTH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(MOTH_CCACHE_PROGRAM ccache)
  if(MOTH_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${MOTH_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${MOTH_CCACHE_PROGRAM})
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>)
if(MOTH_WERROR)
  add_compile_options(-Werror)
endif()
if(MOTH_SANITIZE)
  string(REPLACE ";" "," _moth_san "${MOTH_SANITIZE}")
  add_compile_options(-fsanitize=${_moth_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_moth_san})
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# One library target per source folder. A layer (rt, drivers, control, plant, hil) is made of
# subsystem folders (control/qp, control/rbd, ...); each subsystem is a static library
# moth_<layer>_<sub> built from the .cc files it holds, and the layer target moth_<layer> links them
# all. Adding a file never means editing a shared list; adding a subsystem is one line in the
# layer's CMakeLists.txt.
#   moth_subsystem(<layer> <sub> DEPS <targets...>)
function(moth_subsystem layer sub)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/*.cc)
  list(FILTER _srcs EXCLUDE REGEX "/alloc_hook/")  # linked into executables only
  set(_target moth_${layer}_${sub})
  if(_srcs)
    add_library(${_target} STATIC ${_srcs})
    target_include_directories(${_target} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${_target} PUBLIC ${ARG_DEPS})
  else()  # header-only subsystem
    add_library(${_target} INTERFACE)
    target_include_directories(${_target} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${_target} INTERFACE ${ARG_DEPS})
  endif()
  set_property(GLOBAL APPEND PROPERTY MOTH_${layer}_SUBSYSTEMS ${_target})
endfunction()

#   moth_layer(<layer> [DEPS <targets...>]): the layer target, linking all its subsystems.
function(moth_layer layer)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  get_property(_subs GLOBAL PROPERTY MOTH_${layer}_SUBSYSTEMS)
  add_library(moth_${layer} INTERFACE)
  target_include_directories(moth_${layer} INTERFACE ${PROJECT_SOURCE_DIR})
  target_link_libraries(moth_${layer} INTERFACE ${_subs} ${ARG_DEPS})
endfunction()

add_subdirectory(rt)
add_subdirectory(drivers)
add_subdirectory(control)
add_subdirectory(plant)
add_subdirectory(hil)
add_subdirectory(tools)

if(MOTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

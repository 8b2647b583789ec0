# tools: the moth command-line program (cli/) and the benchmark programs (bench/).
# The non-RT parts behind some commands are libraries of their own, so tests link them:
# mcap/ (the MCAP file writer), record/ (DDS topics to MCAP/CSV), operator/ (the console).
file(GLOB _mcap_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mcap/*.cc)
add_library(moth_tools_mcap STATIC ${_mcap_srcs})
target_include_directories(moth_tools_mcap PUBLIC ${PROJECT_SOURCE_DIR})
include(record/msg_table.cmake)
file(GLOB _record_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/record/*.cc)
add_library(moth_tools_record STATIC ${_record_srcs} ${MOTH_MSG_TABLE_SOURCE})
target_link_libraries(moth_tools_record PUBLIC moth_tools_mcap moth_hil_dds)
file(GLOB _operator_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/operator/*.cc)
add_library(moth_tools_operator STATIC ${_operator_srcs})
target_link_libraries(moth_tools_operator PUBLIC moth_hil_dds)

# fit/ (moth fit): the slave rig fitted to published figures, NLopt's Nelder-Mead (libnlopt-dev).
file(GLOB _fit_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fit/*.cc)
add_library(moth_tools_fit STATIC ${_fit_srcs})
target_include_directories(moth_tools_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(moth_tools_fit PUBLIC moth_hil NLopt::nlopt Threads::Threads)

file(GLOB_RECURSE _cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(moth ${_cli_srcs} $<TARGET_OBJECTS:moth_alloc_hook>)
target_include_directories(moth PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(moth PRIVATE moth_hil moth_tools_record moth_tools_operator moth_tools_fit
                                   CLI11::CLI11)
# moth plot runs this script (python3-matplotlib); MOTH_PLOT_SCRIPT overrides it at run time.
target_compile_definitions(moth PRIVATE
                           MOTH_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot/moth_plot.py")
target_compile_definitions(moth PRIVATE MOTH_VERSION="${PROJECT_VERSION}")

# Each bench/<name>_bench.cc is one Google Benchmark program, moth_bench_<name>.
if(MOTH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB _bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cc)
  foreach(_src IN LISTS _bench_srcs)
    get_filename_component(_stem ${_src} NAME_WE)
    string(REGEX REPLACE "_bench$" "" _stem ${_stem})
    add_executable(moth_bench_${_stem} ${_src} $<TARGET_OBJECTS:moth_alloc_hook>)
    target_link_libraries(moth_bench_${_stem} PRIVATE moth_hil moth_drivers benchmark::benchmark)
    # The ODE world benchmarks build their scenes with the plant tests' scene helpers and
    # robot files.
    if(_stem MATCHES "^ode_")
      target_include_directories(moth_bench_${_stem} PRIVATE ${PROJECT_SOURCE_DIR})
      target_compile_definitions(moth_bench_${_stem} PRIVATE
                                 MOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      target_link_libraries(moth_bench_${_stem} PRIVATE moth_plant_ode)
    endif()
  endforeach()
endif()

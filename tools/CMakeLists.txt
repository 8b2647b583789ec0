# tools: the moth command-line program (cli/) and the benchmark programs (bench/).
file(GLOB_RECURSE _cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(moth ${_cli_srcs} $<TARGET_OBJECTS:moth_alloc_hook>)
target_include_directories(moth PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(moth PRIVATE moth_hil CLI11::CLI11)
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
  endforeach()
endif()

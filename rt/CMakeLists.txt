# rt: the executive core. Standard library and pthreads only.
moth_subsystem(rt core DEPS Threads::Threads)
moth_layer(rt)
# The allocation hook replaces global operator new / malloc. It lives in its own object
# library so that only executables link it (tests, moth, benchmarks), never a library.
add_library(moth_alloc_hook OBJECT core/alloc_hook/alloc_hook.cc)
target_include_directories(moth_alloc_hook PUBLIC ${PROJECT_SOURCE_DIR})

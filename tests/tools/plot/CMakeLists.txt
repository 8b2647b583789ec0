# Runs moth (the executive: threads) and python3-matplotlib.
moth_add_test(tools_plot_test SOURCES plot_test.cc LIBS moth_rt_core LABELS integration threaded)
target_compile_definitions(tools_plot_test PRIVATE MOTH_EXE="$<TARGET_FILE:moth>")
add_dependencies(tools_plot_test moth)

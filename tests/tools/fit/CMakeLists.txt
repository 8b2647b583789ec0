# moth fit: the minimiser on functions with known minima, the fit file's errors, and a short fit
# (hils1 cut to 3 s) that must repeat exactly and write a rig file that reads back as fitted.
moth_add_test(tools_fit_minimizer_test SOURCES bounded_minimizer_test.cc LIBS moth_tools_fit
              LABELS unit)
moth_add_test(tools_fit_test SOURCES fit_config_test.cc rig_fit_test.cc LIBS moth_tools_fit
              LABELS integration)

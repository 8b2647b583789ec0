# The layer rules (layer_rules.h) as tests: check_layers scans the source tree and lists every
# include that breaks them (file:line); on fixture/, a tree built to break each rule, it must
# fail. layering_rules_test checks the checker rule by rule and the fixture's exact list.
add_executable(check_layers check_layers.cc layer_rules.cc)
add_test(NAME layering_check COMMAND check_layers ${PROJECT_SOURCE_DIR})
set_tests_properties(layering_check PROPERTIES LABELS unit)
add_test(NAME layering_check_fails_on_fixture COMMAND check_layers ${CMAKE_CURRENT_SOURCE_DIR}/fixture)
set_tests_properties(layering_check_fails_on_fixture PROPERTIES LABELS unit WILL_FAIL TRUE)

moth_add_test(layering_rules_test SOURCES layer_rules_test.cc layer_rules.cc LABELS unit)
target_compile_definitions(layering_rules_test
                           PRIVATE MOTH_LAYERING_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixture")
# check_layers is a plain program (not a moth_add_test), so the per-label target needs it named.
add_dependencies(moth_tests_unit check_layers)

# The two-process vcan tests (moth devsim + moth run --can ... --clock stepped over vcan0..vcan4):
# tools/vcan-run -n 5 -- ctest -L vcan (tools/test), registered unless -DMOTH_VCAN_TESTS=OFF.
#   tools_devsim_hils1_vcan_test        hils1 (1 s, the push at 0.1 s): log.csv bit-identical to
#                                       the in-process run; the candump -L capture of every bus
#                                       checked against the rig layout (devsim_candump_check)
#   tools_devsim_calibration_vcan_test  table-delay-calibration (a 2.3 s sweep): the same
#                                       identified delays as in-process
#   tools_devsim_can_fault_*_vcan_test  the seven CAN faults of hil/space/README.md: each a fault in
#                                       summary.json and a controlled stop (can_faults_vcan.sh)
# The capture checker itself is a unit test on captures made from the layout.
add_library(moth_test_candump_capture STATIC candump_capture.cc)
target_link_libraries(moth_test_candump_capture PUBLIC moth_drivers_rig moth_drivers_canopen)
moth_add_test(tools_devsim_candump_capture_test SOURCES candump_capture_test.cc
              LIBS moth_test_candump_capture moth_hil_config LABELS unit)
add_executable(devsim_candump_check devsim_candump_check.cc)
target_link_libraries(devsim_candump_check PRIVATE moth_test_candump_capture moth_hil_config)

if(NOT TARGET moth_tests_vcan)
  add_custom_target(moth_tests_vcan)
endif()
add_dependencies(moth_tests_vcan moth devsim_candump_check)
if(MOTH_VCAN_TESTS)
  add_test(NAME tools_devsim_hils1_vcan_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hils1_two_process_vcan.sh $<TARGET_FILE:moth>
                   $<TARGET_FILE:devsim_candump_check> ${CMAKE_SOURCE_DIR})
  set_tests_properties(tools_devsim_hils1_vcan_test PROPERTIES LABELS vcan TIMEOUT 600)
endif()
if(MOTH_VCAN_TESTS)
  add_test(NAME tools_devsim_calibration_vcan_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/calibration_two_process_vcan.sh $<TARGET_FILE:moth>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(tools_devsim_calibration_vcan_test PROPERTIES LABELS vcan TIMEOUT 600)
endif()

# CAN faults over vcan, two processes (can_faults_vcan.sh): bus-off (an error frame from the
# devsim side), heartbeat loss, moth devsim killed mid-run, and EMCY, a missing TPDO, an F/T pair
# mismatch and a drive entering fault, injected by devsim. Like the hils1 test, they run on a
# rig copy with a 1 s heartbeat and a 5 s answer timeout (wall-clock times a loaded guest can miss
# at the shipped 100 ms / 0.1 s); the in-process fault tests (tests/hil/space/can_fault_test.cc)
# cover every kind at the shipped timing.
if(MOTH_VCAN_TESTS)
  foreach(fault_case bus_off heartbeat_loss devsim_killed emcy missing_tpdo ft_pair_mismatch
                     drive_fault)
    add_test(NAME tools_devsim_can_fault_${fault_case}_vcan_test
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/can_faults_vcan.sh $<TARGET_FILE:moth>
                     ${CMAKE_SOURCE_DIR} ${fault_case})
    set_tests_properties(tools_devsim_can_fault_${fault_case}_vcan_test
                         PROPERTIES LABELS vcan TIMEOUT 600)
  endforeach()
endif()

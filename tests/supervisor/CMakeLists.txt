# Tests of umbra::supervisor's pieces on fakes of the fleet and the clock.
# They test internals, so they see the library's private headers.
umbra_add_test(supervisor_fault_injector SOURCES fault_injector_test.cc LIBS umbra::supervisor)
target_include_directories(supervisor_fault_injector_test PRIVATE ${PROJECT_SOURCE_DIR}/supervisor/src)
umbra_add_test(supervisor_silent_restart SOURCES silent_restart_test.cc LIBS umbra::supervisor)
target_include_directories(supervisor_silent_restart_test PRIVATE ${PROJECT_SOURCE_DIR}/supervisor/src)
umbra_add_test(supervisor_supervision SOURCES supervision_test.cc LIBS umbra::supervisor)
umbra_add_test(supervisor_child_process SOURCES child_process_test.cc LIBS umbra::supervisor)

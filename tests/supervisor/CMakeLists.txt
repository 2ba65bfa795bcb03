# Tests of umbra::supervisor's pieces on fakes of the fleet and the clock.
# They test internals, so they see the library's private headers.
umbra_add_test(supervisor_fault_injector SOURCES fault_injector_test.cc LIBS umbra::supervisor)
target_include_directories(supervisor_fault_injector_test PRIVATE ${PROJECT_SOURCE_DIR}/supervisor/src)
umbra_add_test(supervisor_silent_restart SOURCES silent_restart_test.cc LIBS umbra::supervisor)
target_include_directories(supervisor_silent_restart_test PRIVATE ${PROJECT_SOURCE_DIR}/supervisor/src)
umbra_add_test(supervisor_deaf_rejoin SOURCES deaf_rejoin_test.cc LIBS umbra::supervisor)
target_include_directories(supervisor_deaf_rejoin_test PRIVATE ${PROJECT_SOURCE_DIR}/supervisor/src)
umbra_add_test(supervisor_supervision SOURCES supervision_test.cc LIBS umbra::supervisor)
umbra_add_test(supervisor_child_process SOURCES child_process_test.cc LIBS umbra::supervisor)
# On a real DDS domain (227-228), loopback only.
umbra_add_test(supervisor_team_monitor SOURCES team_monitor_test.cc LIBS umbra::supervisor
  LABELS integration ENV SKIP_DEFAULT_XML_FILE=1 UMBRA_PROFILES=${UMBRA_PROFILES_FILE}
  UMBRA_TRANSPORT=local)
target_include_directories(supervisor_team_monitor_test PRIVATE ${PROJECT_SOURCE_DIR}/supervisor/src)

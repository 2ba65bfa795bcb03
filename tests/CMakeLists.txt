# Unit tests mirror the targets they test; integration suites carry their own
# labels (integration, netns, container).
set(umbra_test_dirs core report dashboard fuzz)
if(UMBRA_BUILD_DDS)
  list(APPEND umbra_test_dirs security transport agent sim ros2 supervisor cli integration netns container)
endif()
if(UMBRA_BUILD_PYTHON)
  list(APPEND umbra_test_dirs python)
endif()
foreach(dir ${umbra_test_dirs})
  add_subdirectory(${dir})
endforeach()

# Every C++ file follows .clang-format (fix: scripts/check-format.sh --fix).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(format_check PROPERTIES LABELS lint)
# The pages' scripts (report/assets, dashboard/assets) parse as JavaScript.
find_program(UMBRA_NODE node)
add_test(NAME assets_syntax
  COMMAND ${CMAKE_COMMAND} -DNODE=${UMBRA_NODE} "-DDIRS=${PROJECT_SOURCE_DIR}/report/assets;${PROJECT_SOURCE_DIR}/dashboard/assets"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckScripts.cmake)
set_tests_properties(assets_syntax PROPERTIES LABELS lint)

get_property(umbra_unit_tests GLOBAL PROPERTY UMBRA_UNIT_TESTS)
add_custom_target(unit_tests DEPENDS ${umbra_unit_tests})

# The thread-sanitizer stage (scripts/sanitize-threads.sh): the transport and
# agent suites, the launcher's rejoin, and the programs that Runtime's teams run.
if(UMBRA_BUILD_DDS)
  get_property(umbra_transport_tests GLOBAL PROPERTY UMBRA_transport_TESTS)
  get_property(umbra_agent_tests GLOBAL PROPERTY UMBRA_agent_TESTS)
  add_custom_target(tsan_tests DEPENDS ${umbra_transport_tests} ${umbra_agent_tests}
    transport_test_peer runtime_test supervisor_team_monitor_test umbra umbra-agent umbra-sim)
  # The address-sanitizer stage (scripts/sanitize-fuzz.sh): unit tests, and
  # the integration suites that run teams of processes.
  add_custom_target(asan_tests DEPENDS unit_tests ${umbra_transport_tests} transport_test_peer
    runtime_test faults_test id_claim_test security_test umbra umbra-agent umbra-sim)
endif()

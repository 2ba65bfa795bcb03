# A real container run with podman (tests/container/container_test.sh). Opt-in:
# without UMBRA_CONTAINER_TESTS=1 the script exits 77 and ctest reports it as
# skipped. scripts/container-test.sh runs it directly, without a build tree.
add_test(NAME container_compose_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/container_test.sh)
set_tests_properties(container_compose_run PROPERTIES
  LABELS container
  TIMEOUT 2400
  SKIP_RETURN_CODE 77)

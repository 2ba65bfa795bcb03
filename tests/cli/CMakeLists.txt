# The `umbra`, `umbra-agent` and `umbra-sim` command lines, run as processes.
umbra_add_test(cli LIBS umbra::supervisor nlohmann_json::nlohmann_json LABELS integration
  ENV SKIP_DEFAULT_XML_FILE=1)
target_compile_definitions(cli_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test umbra umbra-agent umbra-sim)

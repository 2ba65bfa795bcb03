# Integration tests: real processes on private DDS domains (loopback + SHM only).
umbra_add_test(runtime LIBS umbra::supervisor umbra::core LABELS integration)
target_compile_definitions(runtime_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

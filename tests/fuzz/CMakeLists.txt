# The fuzz corpora replayed through the fuzz targets with the regular build
# (fuzz/replay_main.cc): every input that ever found a bug must still pass.
add_executable(scenario_replay ${PROJECT_SOURCE_DIR}/fuzz/scenario_fuzzer.cc ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cc)
target_link_libraries(scenario_replay PRIVATE umbra::core)
add_test(NAME fuzz_corpus_scenario COMMAND scenario_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/scenario)
set_tests_properties(fuzz_corpus_scenario PROPERTIES LABELS unit)
set_property(GLOBAL APPEND PROPERTY UMBRA_UNIT_TESTS scenario_replay)
if(UMBRA_BUILD_DDS)
  add_executable(samples_replay ${PROJECT_SOURCE_DIR}/fuzz/samples_fuzzer.cc ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cc)
  target_link_libraries(samples_replay PRIVATE umbra::transport)
  add_test(NAME fuzz_corpus_samples COMMAND samples_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/samples)
  set_tests_properties(fuzz_corpus_samples PROPERTIES LABELS unit)
  set_property(GLOBAL APPEND PROPERTY UMBRA_UNIT_TESTS samples_replay)
endif()

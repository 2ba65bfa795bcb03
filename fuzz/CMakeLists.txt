# libFuzzer targets (clang only): configure with -DUMBRA_BUILD_FUZZ=ON and
# CXX=clang++. Each runs on its corpus in corpus/; crashes found are kept there.
add_executable(scenario_fuzzer scenario_fuzzer.cc)
target_link_libraries(scenario_fuzzer PRIVATE umbra::core)
add_executable(samples_fuzzer samples_fuzzer.cc)
target_link_libraries(samples_fuzzer PRIVATE umbra::transport)
foreach(fuzzer scenario_fuzzer samples_fuzzer)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()

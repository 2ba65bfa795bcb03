# `umbra`, the command line: eval, simulate (and the supervisor's verbs).
add_executable(umbra
  main.cc
  eval_command.cc
  positions_csv.cc
  simulate_command.cc
  random_mission_command.cc
)
target_link_libraries(umbra PRIVATE umbra::core umbra::report umbra::app spdlog::spdlog
  nlohmann_json::nlohmann_json)
if(TARGET umbra::supervisor)
  target_sources(umbra PRIVATE supervisor_commands.cc)
  target_link_libraries(umbra PRIVATE umbra::supervisor)
  target_compile_definitions(umbra PRIVATE UMBRA_WITH_DDS)
endif()
if(TARGET umbra::security)
  target_sources(umbra PRIVATE keys_command.cc)
  target_link_libraries(umbra PRIVATE umbra::security)
  target_compile_definitions(umbra PRIVATE UMBRA_WITH_SECURITY)
endif()

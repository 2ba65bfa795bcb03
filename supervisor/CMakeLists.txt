# umbra::supervisor — the verbs launch, supervise, status and stop of `umbra`.
add_library(umbra_supervisor
  src/child_process.cc
  src/deaf_rejoin.cc
  src/exit_watch.cc
  src/fault_injector.cc
  src/silent_restart.cc
  src/fleet.cc
  src/launch.cc
  src/live_dashboard.cc
  src/monitor_verbs.cc
  src/run_summary.cc
  src/scenario_watch.cc
  src/supervision.cc
  src/team_monitor.cc
  src/team_start.cc
  src/teardown_watchdog.cc
)
add_library(umbra::supervisor ALIAS umbra_supervisor)
target_include_directories(umbra_supervisor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_supervisor
  PUBLIC umbra::core umbra::report umbra::transport
  PRIVATE umbra::dashboard spdlog::spdlog nlohmann_json::nlohmann_json)

# umbra::agent — one robot's control over DDS, and the `umbra-agent` executable.
add_library(umbra_agent
  src/agent_app.cc
  src/agent_core.cc
  src/duplicate_id_guard.cc
  src/id_claim.cc
  src/id_claimer.cc
  src/loop_stats.cc
  src/neighbour_filter.cc
  src/partition_planner.cc
  src/peer_table.cc
  src/spatial_partitions.cc
  src/startup_hold.cc
)
add_library(umbra::agent ALIAS umbra_agent)
target_include_directories(umbra_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_agent
  PUBLIC umbra::core umbra::transport nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog)

add_executable(umbra-agent src/main.cc)
target_link_libraries(umbra-agent PRIVATE umbra::agent umbra::transport umbra::app spdlog::spdlog)

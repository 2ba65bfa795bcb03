# umbra::sim — the simulated hardware bridge, and the `umbra-sim` executable.
add_library(umbra_sim
  src/bridge_state.cc
  src/hardware_model.cc
  src/separation_monitor.cc
  src/sim_app.cc
)
add_library(umbra::sim ALIAS umbra_sim)
target_include_directories(umbra_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_sim
  PUBLIC umbra::core umbra::transport
  PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json)

add_executable(umbra-sim src/main.cc)
target_link_libraries(umbra-sim PRIVATE umbra::sim umbra::transport umbra::app spdlog::spdlog)

# umbra::report — run directories: CSV logs, atomic summary.json, figure.svg, replay.html.
add_library(umbra_report
  src/json_encoding.cc
  src/replay_html.cc
  src/run_directory.cc
  src/simulation_record.cc
  src/svg_figure.cc
)
add_library(umbra::report ALIAS umbra_report)
target_include_directories(umbra_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_report
  PUBLIC umbra::core nlohmann_json::nlohmann_json)
set_target_properties(umbra_report PROPERTIES POSITION_INDEPENDENT_CODE ON)

# umbra::report — run directories: CSV logs, atomic summary.json, figure.svg, replay.html.
add_library(umbra_report
  src/json_encoding.cc
  src/markup.cc
  src/replay_frames.cc
  src/replay_html.cc
  src/replay_reader.cc
  src/run_directory.cc
  src/run_summary.cc
  src/simulation_record.cc
  src/svg_figure.cc
)
add_library(umbra::report ALIAS umbra_report)
target_include_directories(umbra_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_report
  PUBLIC umbra::core nlohmann_json::nlohmann_json)
set_target_properties(umbra_report PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pages' scripts and style live in assets/ as plain .js and .css files (so
# that editors and linters see them); the build embeds them in a header.
umbra_embed_assets(umbra_report
  NAMESPACE umbra::report::assets
  HEADER umbra/report/assets.h
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/assets/error_catcher.js
        ${CMAKE_CURRENT_SOURCE_DIR}/assets/umbra_map.js
        ${CMAKE_CURRENT_SOURCE_DIR}/assets/replay.js
        ${CMAKE_CURRENT_SOURCE_DIR}/assets/replay.css
  NAMES kErrorCatcher kMapScript kReplayScript kReplayStyle)

# umbra::dashboard — the live dashboard's web server and page (no DDS; the
# supervisor feeds it).
find_package(Threads REQUIRED)
add_library(umbra_dashboard
  src/page.cc
  src/server.cc
)
add_library(umbra::dashboard ALIAS umbra_dashboard)
target_include_directories(umbra_dashboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_dashboard
  PUBLIC umbra::report
  PRIVATE Boost::headers Threads::Threads)
# The page's script and style, as report's (assets/, embedded at build time).
umbra_embed_assets(umbra_dashboard
  NAMESPACE umbra::dashboard::assets
  HEADER umbra/dashboard/assets.h
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/assets/dashboard.js
        ${CMAKE_CURRENT_SOURCE_DIR}/assets/dashboard.css
  NAMES kDashboardScript kDashboardStyle)

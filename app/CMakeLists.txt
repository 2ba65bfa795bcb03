# umbra::app — the command-line flags the programs share; the one library
# that knows CLI11 (the others take option structs).
add_library(umbra_app src/flags.cc)
add_library(umbra::app ALIAS umbra_app)
target_include_directories(umbra_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_app PUBLIC CLI11::CLI11 PRIVATE spdlog::spdlog)
if(TARGET umbra::transport)
  target_sources(umbra_app PRIVATE src/dds_flags.cc)
  target_link_libraries(umbra_app PUBLIC umbra::transport)
  target_compile_definitions(umbra_app PUBLIC UMBRA_APP_WITH_DDS)
endif()

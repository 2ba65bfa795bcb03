# umbra::transport — the thin layer over Fast DDS: participant, topics, QoS,
# profiles, and the one place where messages and core types are converted.
add_library(umbra_transport
  src/convert.cc
  src/dds_flags.cc
  src/stop_signals.cc
  src/field_filter.cc
  src/options.cc
  src/participant.cc
  src/participant_core.cc
  src/type_objects.cc
  src/shm_cleanup.cc
  src/writer_tracker.cc
)
add_library(umbra::transport ALIAS umbra_transport)
target_include_directories(umbra_transport
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(umbra_transport PUBLIC umbra::idl umbra::core umbra::security fastrtps)
set_target_properties(umbra_transport PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The shipped profiles: found at run time next to the executable, in
# ../share/umbra, or (the compiled-in fallback) in this source tree.
set(UMBRA_PROFILES_FILE ${CMAKE_CURRENT_SOURCE_DIR}/profiles/umbra_profiles.xml
    CACHE INTERNAL "Umbra's Fast DDS profiles file")
target_compile_definitions(umbra_transport
  PRIVATE UMBRA_SOURCE_PROFILES_FILE="${UMBRA_PROFILES_FILE}")
configure_file(${UMBRA_PROFILES_FILE} ${CMAKE_BINARY_DIR}/umbra_profiles.xml COPYONLY)
install(FILES ${UMBRA_PROFILES_FILE} DESTINATION share/umbra)

# umbra_stage_profiles(<target>): copy the profiles next to an executable.
function(umbra_stage_profiles target)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${UMBRA_PROFILES_FILE}
            $<TARGET_FILE_DIR:${target}>/umbra_profiles.xml
    VERBATIM)
endfunction()

# Tests of umbra::transport. The DDS tests use the loopback-only profile and
# their own domain ids (40-59); see transport/README.md.
set(umbra_transport_test_env
  SKIP_DEFAULT_XML_FILE=1
  UMBRA_PROFILES=${UMBRA_PROFILES_FILE}
  UMBRA_TRANSPORT=local)

umbra_add_test(transport_convert SOURCES convert_test.cc LIBS umbra::transport)
umbra_add_test(transport_options SOURCES options_test.cc LIBS umbra::transport
  ENV SKIP_DEFAULT_XML_FILE=1)
umbra_add_test(transport_writer_tracker SOURCES writer_tracker_test.cc LIBS umbra::transport)
target_include_directories(transport_writer_tracker_test
  PRIVATE $<TARGET_PROPERTY:umbra_transport,SOURCE_DIR>/src)

umbra_add_test(transport_field_filter SOURCES field_filter_test.cc LIBS umbra::transport)
target_include_directories(transport_field_filter_test
  PRIVATE $<TARGET_PROPERTY:umbra_transport,SOURCE_DIR>/src)

umbra_add_test(transport_pubsub SOURCES pubsub_test.cc LIBS umbra::transport
  LABELS integration ENV ${umbra_transport_test_env})

add_executable(transport_test_peer transport_peer.cc)
target_link_libraries(transport_test_peer PRIVATE umbra::transport)
umbra_add_test(transport_liveliness SOURCES liveliness_test.cc LIBS umbra::transport
  LABELS integration ENV ${umbra_transport_test_env})
target_compile_definitions(transport_liveliness_test
  PRIVATE UMBRA_TRANSPORT_PEER="$<TARGET_FILE:transport_test_peer>")
add_dependencies(transport_liveliness_test transport_test_peer)

# Reads the shipped XML without creating a participant: no DDS traffic.
umbra_add_test(transport_profiles SOURCES profiles_test.cc LIBS umbra::transport
  ENV ${umbra_transport_test_env})

# Signals sent to the test process itself (each test is its own process).
umbra_add_test(transport_stop_signals SOURCES stop_signals_test.cc LIBS umbra::transport)
umbra_add_test(transport_shm_cleanup SOURCES shm_cleanup_test.cc LIBS umbra::transport)

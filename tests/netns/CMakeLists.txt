# Packet loss on all DDS traffic (issue 5, section 3): the bridge, every agent
# and the supervisor in network namespaces of their own, nftables dropping
# P = 0, 10, 30 and 50 % of the UDP datagrams (scripts/netns-loss-rig.sh,
# docs/reliability.md). Needs root; skipped (exit 77) otherwise. DDS domain 112.
if(TARGET umbra AND TARGET umbra-agent AND TARGET umbra-sim)
  add_test(NAME netns_loss
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/loss_test.sh $<TARGET_FILE_DIR:umbra>
            ${CMAKE_CURRENT_SOURCE_DIR}/four-robots.yaml ${CMAKE_CURRENT_BINARY_DIR}/netns_loss 112)
  # Four runs of at most max_time_s 180 + 60 s margin each; typically far less.
  set_tests_properties(netns_loss PROPERTIES
    LABELS "integration;netns"
    TIMEOUT 1200
    SKIP_RETURN_CODE 77
    RUN_SERIAL TRUE)
endif()

# Multi-host (issue 7): sixteen agents over three namespaces, Discovery Server
# started by `umbra launch`, neighbour filter on (tests/netns/multihost_test.sh).
# DDS domain 113.
if(TARGET umbra AND TARGET umbra-agent AND TARGET umbra-sim)
  add_test(NAME netns_multihost
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.sh $<TARGET_FILE_DIR:umbra>
            ${CMAKE_CURRENT_BINARY_DIR}/netns_multihost 113 --no-tile-partitions)
  set_tests_properties(netns_multihost PROPERTIES
    LABELS "integration;netns"
    TIMEOUT 400
    SKIP_RETURN_CODE 77
    RUN_SERIAL TRUE)
  # netns_multihost has the content filter alone; this one the default, tile
  # partitions too (agent/spatial_partitions.h). Domain 114.
  add_test(NAME netns_multihost_tiles
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.sh $<TARGET_FILE_DIR:umbra>
            ${CMAKE_CURRENT_BINARY_DIR}/netns_multihost_tiles 114 --tile-partitions)
  set_tests_properties(netns_multihost_tiles PROPERTIES
    LABELS "integration;netns"
    TIMEOUT 400
    SKIP_RETURN_CODE 77
    RUN_SERIAL TRUE)
endif()

# DDS Security on the wire: the mission's name in a plain capture, never in a
# secure one (tests/netns/capture_secure_test.sh). Needs root. Domain 134.
if(TARGET umbra AND TARGET umbra-agent AND TARGET umbra-sim)
  add_test(NAME netns_capture_secure
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/capture_secure_test.sh $<TARGET_FILE_DIR:umbra>
            ${PROJECT_SOURCE_DIR}/scenarios/two-robots.yaml 134)
  set_tests_properties(netns_capture_secure PROPERTIES
    LABELS "integration;netns"
    TIMEOUT 400
    SKIP_RETURN_CODE 77
    RUN_SERIAL TRUE)
endif()

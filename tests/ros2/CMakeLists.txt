# The ROS 2 bridge: unit tests of its frames, and integration tests against
# fake robots on Eclipse Cyclone DDS (another vendor, from the same standard
# message IDL compiled by Cyclone's idlc; domains 167-172).
umbra_add_test(ros2_robot_frames LIBS umbra::ros2 umbra::core)
umbra_add_test(ros2_hold_log LIBS umbra::ros2)

find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  # A suite that cannot be built is reported, not skipped.
  add_test(NAME ros2_bridge_suite_missing
    COMMAND ${CMAKE_COMMAND} -E echo "the ROS 2 bridge tests need cyclonedds-dev and cyclonedds-tools (scripts/install-deps.sh with UMBRA_EXTRA_DEPS=1)")
  set_tests_properties(ros2_bridge_suite_missing PROPERTIES LABELS integration WILL_FAIL TRUE)
  return()
endif()
enable_language(C)
idlc_generate(TARGET umbra_test_ros2_wire_c FILES ${PROJECT_SOURCE_DIR}/ros2/idl/ros2_wire.idl)
# Umbra's own messages too, as another vendor reads them (final types: what
# fastddsgen makes of them).
idlc_generate(TARGET umbra_test_umbra_wire_c FILES ${PROJECT_SOURCE_DIR}/idl/messages.idl DEFAULT_EXTENSIBILITY final)
add_executable(fake_ros2_robot fake_ros2_robot.cc)
target_link_libraries(fake_ros2_robot PRIVATE umbra_test_ros2_wire_c umbra_test_umbra_wire_c CycloneDDS::ddsc
  CLI11::CLI11)

umbra_add_test(ros2_bridge LIBS umbra::supervisor umbra::core LABELS integration TEAM)
target_include_directories(ros2_bridge_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration)
target_compile_definitions(ros2_bridge_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UMBRA_CYCLONE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds_loopback.xml")
add_dependencies(ros2_bridge_test umbra umbra-agent umbra-ros2-bridge fake_ros2_robot)

# umbra::ros2 — the ROS 2 hardware bridge (`umbra-ros2-bridge`): ROS 2's
# standard messages (idl/ros2_wire.idl, generated here by fastddsgen) on the
# ROS side, Umbra's own topics on the other.
set(umbra_ros2_wire_out ${CMAKE_CURRENT_BINARY_DIR}/generated/umbra/ros2/wire)
set(umbra_ros2_wire_sources ${umbra_ros2_wire_out}/ros2_wire.cxx ${umbra_ros2_wire_out}/ros2_wirePubSubTypes.cxx)
set(umbra_ros2_wire_headers ${umbra_ros2_wire_out}/ros2_wire.h ${umbra_ros2_wire_out}/ros2_wirePubSubTypes.h)
add_custom_command(
  OUTPUT ${umbra_ros2_wire_sources} ${umbra_ros2_wire_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${umbra_ros2_wire_out}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -cs -replace -d ${umbra_ros2_wire_out} ${CMAKE_CURRENT_SOURCE_DIR}/idl/ros2_wire.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/ros2_wire.idl
  COMMENT "fastddsgen: generating the ROS 2 message types from ros2_wire.idl"
  VERBATIM)
set_source_files_properties(${umbra_ros2_wire_sources} PROPERTIES COMPILE_OPTIONS "-w")

add_library(umbra_ros2
  src/hold_log.cc
  src/robot_frames.cc
  src/ros_side.cc
  src/ros2_bridge_app.cc
  ${umbra_ros2_wire_sources}
  ${umbra_ros2_wire_headers}
)
add_library(umbra::ros2 ALIAS umbra_ros2)
target_include_directories(umbra_ros2
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(umbra_ros2 SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(umbra_ros2
  PUBLIC umbra::core umbra::sim umbra::transport
  PRIVATE fastcdr fastrtps spdlog::spdlog)

add_executable(umbra-ros2-bridge src/main.cc)
target_link_libraries(umbra-ros2-bridge PRIVATE umbra::ros2 umbra::transport umbra::app spdlog::spdlog)

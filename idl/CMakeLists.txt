# umbra::idl — the DDS message types, generated from messages.idl at build time.
# Pure DDS types: no dependency on umbra::core. Include as "umbra/idl/messages.h"
# (the types) and "umbra/idl/messagesPubSubTypes.h" (the TopicDataTypes).
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(umbra_idl_out ${CMAKE_CURRENT_BINARY_DIR}/generated/umbra/idl)
set(umbra_idl_sources
  ${umbra_idl_out}/messages.cxx
  ${umbra_idl_out}/messagesPubSubTypes.cxx
  ${umbra_idl_out}/messagesTypeObject.cxx)
set(umbra_idl_headers
  ${umbra_idl_out}/messages.h
  ${umbra_idl_out}/messagesPubSubTypes.h
  ${umbra_idl_out}/messagesTypeObject.h)

add_custom_command(
  OUTPUT ${umbra_idl_sources} ${umbra_idl_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${umbra_idl_out}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -typeobject -cs -replace -d ${umbra_idl_out}
          ${CMAKE_CURRENT_SOURCE_DIR}/messages.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/messages.idl
  COMMENT "fastddsgen: generating the Umbra DDS types from messages.idl"
  VERBATIM)

add_library(umbra_idl ${umbra_idl_sources} ${umbra_idl_headers})
add_library(umbra::idl ALIAS umbra_idl)
target_include_directories(umbra_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(umbra_idl PUBLIC fastcdr fastrtps)
# messagesTypeObject.h says `using namespace eprosima::fastrtps::types;` at
# global scope, and messages.cxx includes it before <fastcdr/Cdr.h>. In C++20
# the reversed operator==(T, const ReturnCode_t&) of fastrtps/types/TypesBase.h
# then makes Cdr.h's own comparisons ambiguous, so the generated code is C++17.
# (C++20 code must include messagesTypeObject.h after every Fast DDS header.)
set_target_properties(umbra_idl PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_STANDARD 17)
# The generated code is not ours to fix: silence its warnings, and only its own.
set_source_files_properties(${umbra_idl_sources} PROPERTIES COMPILE_OPTIONS "-w")

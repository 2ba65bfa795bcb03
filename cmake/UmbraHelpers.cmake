# umbra_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [ENV VAR=VALUE ...] [SERIAL] [TEAM])
# One GoogleTest executable, registered with ctest by gtest_discover_tests.
# ENV sets environment variables for every test case of the executable, on
# top of a pinned environment (transport local, no inherited profile, bundle
# or Discovery Server);
# SERIAL runs each case alone (RUN_SERIAL), for runs whose result depends on
# the CPU they get; TEAM marks cases that run a team of processes: they take
# the lock `umbra_team`, so two teams never share the 2 cores, while light
# tests still run beside them.
include(GoogleTest)
function(umbra_add_test name)
  cmake_parse_arguments(ARG "SERIAL;TEAM" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES ${name}_test.cc)
  endif()
  add_executable(${name}_test ${ARG_SOURCES})
  target_link_libraries(${name}_test PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  if("unit" IN_LIST labels)
    # The `unit_tests` target builds these alone (the sanitizer stage uses it).
    set_property(GLOBAL APPEND PROPERTY UMBRA_UNIT_TESTS ${name}_test)
  endif()
  # A label and a list per test folder, for the sanitizer stages' selections.
  get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  list(APPEND labels "dir:${folder}")
  set_property(GLOBAL APPEND PROPERTY UMBRA_${folder}_TESTS ${name}_test)
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  set(lock "")
  set(cost 0)
  if(ARG_TEAM)
    # Started first: the locked suites run one after another, the longest chain.
    set(lock umbra_team)
    set(cost 100)
  endif()
  gtest_discover_tests(${name}_test
    TEST_LIST ${name}_TESTS
    PROPERTIES RUN_SERIAL ${serial} RESOURCE_LOCK "${lock}" COST ${cost}
    DISCOVERY_TIMEOUT 60)
  # Every test runs in a pinned environment: DDS on this machine only (shared
  # memory and loopback), no default XML profile, no security bundle or
  # Discovery Server inherited from the user's shell; then the test's own ENV.
  # gtest_discover_tests' PROPERTIES flattens list values, so these and the
  # labels are set on the discovered tests from a ctest include file.
  set(env_changes
    "UMBRA_TRANSPORT=set:local" "SKIP_DEFAULT_XML_FILE=set:1" "UMBRA_SECURE=unset:"
    "ROS_DISCOVERY_SERVER=unset:" "FASTRTPS_DEFAULT_PROFILES_FILE=unset:" "FASTDDS_DEFAULT_PROFILES_FILE=unset:")
  foreach(assignment ${ARG_ENV})
    string(REGEX REPLACE "^([^=]+)=(.*)$" "\\1=set:\\2" change "${assignment}")
    list(APPEND env_changes "${change}")
  endforeach()
  set(env_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_test_env.cmake)
  file(WRITE ${env_file}
    "if(${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT_MODIFICATION \"${env_changes}\" LABELS \"${labels}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${env_file})
endfunction()

# umbra_embed_assets(TARGET NAMESPACE HEADER FILES ... NAMES ...)
# Embeds each file (a page's .js or .css, kept as a real file so that editors
# and linters see it) in the generated header HEADER (a path under
# generated/, relative to the target's binary folder) as an
# `inline constexpr std::string_view` of NAMESPACE, the names given by NAMES
# in the same order. The header is a PRIVATE source of TARGET and its folder
# a PUBLIC include directory.
function(umbra_embed_assets target)
  cmake_parse_arguments(ARG "" "NAMESPACE;HEADER" "FILES;NAMES" ${ARGN})
  set(header ${CMAKE_CURRENT_BINARY_DIR}/generated/${ARG_HEADER})
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} "-DINPUTS=${ARG_FILES}" "-DNAMES=${ARG_NAMES}"
            -DOUTPUT=${header} -DNAMESPACE=${ARG_NAMESPACE}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedAssets.cmake
    DEPENDS ${ARG_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedAssets.cmake
    COMMENT "Embedding ${ARG_HEADER}"
    VERBATIM)
  target_sources(${target} PRIVATE ${header})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
endfunction()

# umbra_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [ENV VAR=VALUE ...] [SERIAL])
# One GoogleTest executable, registered with ctest by gtest_discover_tests.
# ENV sets environment variables for every test case of the executable;
# SERIAL runs each case alone (RUN_SERIAL), for runs whose result depends on
# the CPU they get.
include(GoogleTest)
function(umbra_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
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
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name}_test
    TEST_LIST ${name}_TESTS
    PROPERTIES LABELS "${labels}" RUN_SERIAL ${serial}
    DISCOVERY_TIMEOUT 60)
  if(ARG_ENV)
    # gtest_discover_tests' PROPERTIES flattens a list-valued ENVIRONMENT, so
    # set it on the discovered tests from a ctest include file instead.
    set(env_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_test_env.cmake)
    file(WRITE ${env_file}
      "if(${name}_TESTS)\n"
      "  set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT \"${ARG_ENV}\")\n"
      "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${env_file})
  endif()
endfunction()

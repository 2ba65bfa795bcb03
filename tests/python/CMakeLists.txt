# The Python package's pytest suites (python3-pytest), each against the CLI
# it mirrors. Bare pytest: no cache in the source tree; a skipped test fails
# its suite (conftest.py) and no test collected is exit 5: a suite that did not run is no pass.
set(python_suites scenario evaluate simulate read_run example)
if(UMBRA_BUILD_DDS)
  list(APPEND python_suites launch_run)  # `umbra launch` needs the DDS runtime
endif()
foreach(suite IN LISTS python_suites)
  add_test(NAME python_${suite}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs
            ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${suite} PROPERTIES
    LABELS "python;dir:python"
    ENVIRONMENT_MODIFICATION
      "PYTHONPATH=set:${CMAKE_BINARY_DIR}/python;UMBRA_CLI=set:$<TARGET_FILE:umbra>;UMBRA_SOURCE_DIR=set:${PROJECT_SOURCE_DIR};MPLBACKEND=set:Agg;PYTHONDONTWRITEBYTECODE=set:1;UMBRA_TRANSPORT=set:local;SKIP_DEFAULT_XML_FILE=set:1;UMBRA_SECURE=unset:;ROS_DISCOVERY_SERVER=unset:;FASTRTPS_DEFAULT_PROFILES_FILE=unset:;FASTDDS_DEFAULT_PROFILES_FILE=unset:")
endforeach()

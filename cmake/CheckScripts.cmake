# Run as a script (cmake -P) by the ctest assets_syntax: `node --check` on
# every .js file in DIR. Fails without node (UMBRA_EXTRA_DEPS=1
# scripts/install-deps.sh installs it): a check that did not run is no pass.
if(NOT NODE OR NOT EXISTS "${NODE}")
  message(FATAL_ERROR "assets_syntax: node not found (UMBRA_EXTRA_DEPS=1 scripts/install-deps.sh installs nodejs)")
endif()
file(GLOB scripts "${DIR}/*.js")
list(LENGTH scripts count)
if(count EQUAL 0)
  message(FATAL_ERROR "assets_syntax: no .js files in ${DIR}")
endif()
foreach(script ${scripts})
  execute_process(COMMAND "${NODE}" --check "${script}" RESULT_VARIABLE status ERROR_VARIABLE error)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "assets_syntax: ${script} does not parse:\n${error}")
  endif()
endforeach()
message(STATUS "assets_syntax: ${count} scripts parse")

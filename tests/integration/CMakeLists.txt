# Integration tests: real processes on private DDS domains (loopback + SHM only).
# TEAM: one team of processes at a time (RESOURCE_LOCK umbra_team), for the
# suites whose teams run longest (runtime, faults, bodies); the others may
# share the cores with one of them (CI near 45 minutes). A test that fails in
# scripts/test.sh runs once more, alone, and is named in its summary.
umbra_add_test(runtime LIBS umbra::supervisor umbra::core LABELS integration TEAM)
target_compile_definitions(runtime_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# umbra-agent without --id: ten agents claim ten ids, an eleventh exits (domains 101-102).
umbra_add_test(id_claim LIBS umbra::supervisor umbra::core LABELS integration
  ENV SKIP_DEFAULT_XML_FILE=1 UMBRA_TRANSPORT=local)
target_compile_definitions(id_claim_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(id_claim_test umbra-agent umbra-sim)
umbra_add_test(faults LIBS umbra::supervisor umbra::core LABELS integration TEAM)
target_compile_definitions(faults_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Carpin's Fig. 3 analogues: simulate (in-process) and `umbra launch` (domains 93-95).
umbra_add_test(paper LIBS umbra::supervisor umbra::core LABELS integration)
target_compile_definitions(paper_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(paper_test umbra umbra-agent umbra-sim)

# replay.html in a real (headless) browser; skipped (77) only when chromium is absent.
add_test(NAME replay_browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.sh $<TARGET_FILE:umbra>
          ${PROJECT_SOURCE_DIR}/scenarios/paper-fig3a.yaml)
set_tests_properties(replay_browser PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300)

# The dashboard's shell/Python tests: one team at a time, pinned transport,
# 77 means skipped (no Chromium), which CI counts against the run.
function(umbra_add_dashboard_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT ${timeout}
    RESOURCE_LOCK umbra_team ENVIRONMENT "SKIP_DEFAULT_XML_FILE=1;UMBRA_TRANSPORT=local")
endfunction()
set(umbra_scenarios ${PROJECT_SOURCE_DIR}/scenarios)
set(umbra_compare ${PROJECT_SOURCE_DIR}/scripts/compare_runs.py)
# A launched team in a real (headless) browser, domain 174.
umbra_add_dashboard_test(dashboard_browser 300 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_browser_test.sh
  $<TARGET_FILE:umbra> ${umbra_scenarios}/default.yaml 174)
# A mission changed through the dashboard's API mid-run, then re-simulated, domain 177.
umbra_add_dashboard_test(dashboard_mission 400 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_mission_test.sh
  $<TARGET_FILE:umbra> ${umbra_scenarios}/paper-fig3a.yaml 177 ${umbra_compare})
# The page's mission editor driven in headless Chromium (drag, publish, a refused k2, stop), domain 182.
umbra_add_dashboard_test(dashboard_editor 300 python3 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_editor_test.py
  $<TARGET_FILE:umbra> ${umbra_scenarios}/paper-fig3a.yaml 182)
# The server under misuse while the team runs, domain 179.
umbra_add_dashboard_test(dashboard_abuse 300 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_abuse_test.sh
  $<TARGET_FILE:umbra> ${umbra_scenarios}/paper-fig3a.yaml 179 ${umbra_compare})

# Robots with bodies on a pile-up mission with 10% loss, through umbra launch (domains 70-72).
# One team at a time (they ran alone, RUN_SERIAL, until the default mission's
# test accepted every end simulate reaches from starts within 1 cm: under a
# second launch's load it had once ended at H -4.09, one of those ends).
umbra_add_test(bodies LIBS umbra::supervisor umbra::core LABELS integration TEAM)
target_compile_definitions(bodies_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bodies_test umbra umbra-agent umbra-sim)

# Cumulative exposure: launch of scenarios/detour.yaml, bent paths, against simulate (domain 163).
umbra_add_test(exposure_run LIBS umbra::supervisor umbra::core LABELS integration)
target_compile_definitions(exposure_run_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(exposure_run_test umbra umbra-agent umbra-sim)

# DDS Security: umbra keys, a secure team, an outsider, refused identities (domains 131-132).
umbra_add_test(security LIBS umbra::supervisor umbra::core LABELS integration)
target_compile_definitions(security_test PRIVATE
  UMBRA_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(security_test umbra umbra-agent umbra-sim)

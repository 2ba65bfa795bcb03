# Tests of umbra::core, one executable per component.
umbra_add_test(cell_integrals SOURCES cell_integrals_test.cc reference_quadrature.cc
  LIBS umbra::core Boost::headers)
umbra_add_test(check LIBS umbra::core)
umbra_add_test(controller LIBS umbra::core)
umbra_add_test(joint_projection LIBS umbra::core)
# The independent KKT check the sweeps use (tests/support/joint_kkt.h).
umbra_add_test(joint_kkt LIBS umbra::core)
umbra_add_test(contact_safety LIBS umbra::core)
umbra_add_test(own_speed_history LIBS umbra::core)
# The sweep of random missions (scripts/sweep.sh runs a hundred): label sweep, outside the quick unit run.
umbra_add_test(random_missions LIBS umbra::core LABELS sweep)
umbra_add_test(objective SOURCES objective_test.cc reference_quadrature.cc LIBS umbra::core)
umbra_add_test(path_exposure LIBS umbra::core)
umbra_add_test(scenario LIBS umbra::core)
# The shipped scenarios/*.yaml are loaded from the source tree.
target_compile_definitions(scenario_test PRIVATE UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
umbra_add_test(simulation LIBS umbra::core)
target_compile_definitions(simulation_test PRIVATE UMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
umbra_add_test(unicycle LIBS umbra::core)
umbra_add_test(ros2_links LIBS umbra::core)
umbra_add_test(voronoi LIBS umbra::core)
umbra_add_test(neighbourhood LIBS umbra::core)
# Owen's T is internal to the core (core/src/owens_t.h).
umbra_add_test(owens_t LIBS umbra::core Boost::headers)
target_include_directories(owens_t_test PRIVATE $<TARGET_PROPERTY:umbra_core,SOURCE_DIR>/src)
# The vector exp and erfc are internal to the core (core/src/batch_math.h).
umbra_add_test(batch_math LIBS umbra::core)
target_include_directories(batch_math_test PRIVATE $<TARGET_PROPERTY:umbra_core,SOURCE_DIR>/src)

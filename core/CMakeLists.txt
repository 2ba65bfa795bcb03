# umbra::core — the pure mathematics. No DDS, no I/O beyond reading scenarios.
# CGAL's usage requirements add -frounding-math, which its interval filters
# need but which corrupted Boost.Math's Owen's T (results off by 1e43). So only
# the Delaunay code is compiled with CGAL's flags, as an internal object set.
add_library(umbra_core_cgal OBJECT src/voronoi.cc)
target_include_directories(umbra_core_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_core_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)
set_target_properties(umbra_core_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(umbra_core
  src/batch_math.cc
  src/cell_integrals.cc
  src/check.cc
  src/owens_t.cc
  src/control_law.cc
  src/contact_safety.cc
  src/joint_projection.cc
  src/nonnegative_qp.cc
  src/controller.cc
  src/gaussian_mixture.cc
  src/geometry.cc
  src/neighbourhood.cc
  src/objective.cc
  src/own_speed_history.cc
  src/path_exposure.cc
  src/fault_schedule.cc
  src/scenario.cc
  src/scenario_yaml.cc
  src/random_mission.cc
  src/ros2_links.cc
  src/yaml_reader.cc
  src/simulation.cc
  src/team_evaluation.cc
  src/unicycle.cc
  $<TARGET_OBJECTS:umbra_core_cgal>
)
add_library(umbra::core ALIAS umbra_core)
target_include_directories(umbra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_core
  PUBLIC Eigen3::Eigen
  PRIVATE $<LINK_ONLY:CGAL::CGAL> Boost::headers yaml-cpp)
set_target_properties(umbra_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# glibc's vector maths library for the integrals' exps (core/src/batch_exp.h).
include(CheckLibraryExists)
check_library_exists(mvec _ZGVbN2v_exp "" UMBRA_HAVE_LIBMVEC)
if(UMBRA_HAVE_LIBMVEC AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(umbra_core PRIVATE UMBRA_HAVE_LIBMVEC)
  target_link_libraries(umbra_core PRIVATE mvec)
endif()

# umbra::core — the pure mathematics. No DDS, no I/O beyond reading scenarios.
add_library(umbra_core
  src/cell_integrals.cc
  src/control_law.cc
  src/controller.cc
  src/gaussian_mixture.cc
  src/geometry.cc
  src/objective.cc
  src/scenario.cc
  src/simulation.cc
  src/voronoi.cc
)
add_library(umbra::core ALIAS umbra_core)
target_include_directories(umbra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(umbra_core PRIVATE BOOST_MATH_PROMOTE_DOUBLE_POLICY=false)
target_link_libraries(umbra_core
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL Boost::headers yaml-cpp)
set_target_properties(umbra_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

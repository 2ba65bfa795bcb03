# Tests of umbra::core, one executable per component.
umbra_add_test(cell_integrals LIBS umbra::core)
umbra_add_test(controller LIBS umbra::core)
umbra_add_test(objective LIBS umbra::core)
umbra_add_test(simulation LIBS umbra::core)
umbra_add_test(voronoi LIBS umbra::core)

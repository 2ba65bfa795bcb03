# Tests of umbra::sim's model of the robots (no DDS participant).
umbra_add_test(sim_hardware_model SOURCES hardware_model_test.cc LIBS umbra::sim)

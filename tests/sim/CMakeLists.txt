# Tests of umbra::sim's model of the robots and its state file (no DDS participant).
umbra_add_test(sim_hardware_model SOURCES hardware_model_test.cc LIBS umbra::sim)
umbra_add_test(sim_bridge_state SOURCES bridge_state_test.cc LIBS umbra::sim)

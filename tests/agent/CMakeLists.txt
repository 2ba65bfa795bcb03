# Tests of umbra::agent's pure logic (no DDS participant).
umbra_add_test(agent_id_claim SOURCES id_claim_test.cc LIBS umbra::agent)
umbra_add_test(agent_neighbour_filter SOURCES neighbour_filter_test.cc LIBS umbra::agent)
umbra_add_test(agent_spatial_partitions SOURCES spatial_partitions_test.cc LIBS umbra::agent)
umbra_add_test(agent_core SOURCES agent_core_test.cc LIBS umbra::agent)
umbra_add_test(agent_bodies SOURCES agent_bodies_test.cc LIBS umbra::agent umbra::sim)

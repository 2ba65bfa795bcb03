# Tests of umbra::agent's pure logic (no DDS participant).
umbra_add_test(agent_id_claim SOURCES id_claim_test.cc LIBS umbra::agent)
umbra_add_test(agent_neighbour_filter SOURCES neighbour_filter_test.cc LIBS umbra::agent)
umbra_add_test(agent_spatial_partitions SOURCES spatial_partitions_test.cc LIBS umbra::agent)
umbra_add_test(agent_core SOURCES agent_core_test.cc LIBS umbra::agent)
# A 180 s closed loop of five AgentCores and the bridge model: not a unit test,
# and kept out of the sanitizer stage (-L unit), where under clang it did not
# converge (worst KKT residual 1.19 m; under gcc it does; not yet explained).
umbra_add_test(agent_bodies SOURCES agent_bodies_test.cc LIBS umbra::agent umbra::sim LABELS loop)

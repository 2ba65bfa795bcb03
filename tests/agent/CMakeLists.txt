# Tests of umbra::agent's pure logic (no DDS participant).
umbra_add_test(agent_id_claim SOURCES id_claim_test.cc LIBS umbra::agent)
umbra_add_test(agent_neighbour_filter SOURCES neighbour_filter_test.cc LIBS umbra::agent)
umbra_add_test(agent_spatial_partitions SOURCES spatial_partitions_test.cc LIBS umbra::agent)
umbra_add_test(agent_core SOURCES agent_core_test.cc LIBS umbra::agent)
umbra_add_test(agent_peer_table SOURCES peer_table_test.cc LIBS umbra::agent)
umbra_add_test(agent_duplicate_id_guard SOURCES duplicate_id_guard_test.cc LIBS umbra::agent)
umbra_add_test(agent_startup_hold SOURCES startup_hold_test.cc LIBS umbra::agent)
umbra_add_test(agent_partition_planner SOURCES partition_planner_test.cc LIBS umbra::agent)
# Closed loops of AgentCores and the bridge model (lockstep_team.h), minutes
# of mission time each: not unit tests, and kept out of the sanitizer stage.
umbra_add_test(agent_bodies SOURCES agent_bodies_test.cc LIBS umbra::agent umbra::sim LABELS loop)
umbra_add_test(agent_teams SOURCES agent_teams_test.cc LIBS umbra::agent umbra::sim LABELS loop)

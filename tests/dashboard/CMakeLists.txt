# Tests of umbra::dashboard (loopback TCP only).
umbra_add_test(dashboard_server LIBS umbra::dashboard)

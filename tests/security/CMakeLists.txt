umbra_add_test(keystore LIBS umbra::security)

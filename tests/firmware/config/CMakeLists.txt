skid_add_test(config_tests SOURCES param_table_test.cpp LIBS skid_core LABELS firmware config)

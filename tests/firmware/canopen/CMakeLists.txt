skid_add_test(canopen_tests
  SOURCES codec_test.cpp object_dictionary_test.cpp sdo_test.cpp pdo_test.cpp cia402_test.cpp robot_bus_layout_test.cpp startup_sequencer_test.cpp
  LIBS skid_core
  LABELS firmware canopen)

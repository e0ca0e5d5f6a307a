# The Linux board's robot file loader (yaml-cpp).
skid_add_test(robot_file_tests SOURCES robot_file_test.cpp LIBS skid_config_file LABELS firmware board)
target_compile_definitions(robot_file_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKID_TEST_NO_LEAK_DETECTION)


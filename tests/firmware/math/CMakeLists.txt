find_package(Threads REQUIRED)
skid_add_test(fixed_point_tests
  SOURCES fixed/arithmetic_test.cpp fixed/elementary_test.cpp fixed/events_test.cpp fixed/wide_uint_test.cpp
          fixed/eigen_test.cpp
  LIBS skid_math)
skid_add_test(fixed_point_thread_tests SOURCES fixed/events_thread_test.cpp LIBS skid_math Threads::Threads
  LABELS "no-qemu-user")

skid_add_test(trajectory_tests
  SOURCES
    heading_test.cpp
    circle_trajectory_test.cpp
    polynomial_trajectory_test.cpp
    sine_trajectory_test.cpp
    spline_trajectory_test.cpp
    any_trajectory_test.cpp
  LIBS skid_core)
# Every sample() in these tests runs with Eigen's heap guard armed (trajectory_test_support.hpp).
target_compile_definitions(trajectory_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC)
skid_add_test(fixed_point_trajectory_tests SOURCES fixed_point_trajectory_test.cpp LIBS skid_core)

# Linux HAL: SocketCAN bus, POSIX monotonic clock, real-time set-up (host and onboard Linux builds).
add_library(skid_hal_linux STATIC
  can_error_frame.cpp
  posix_clock.cpp
  realtime.cpp
  socketcan_bus.cpp)
target_link_libraries(skid_hal_linux PUBLIC skid_hal_iface skid_config PRIVATE skid_warnings)
find_package(Threads REQUIRED)
target_link_libraries(skid_hal_linux PUBLIC Threads::Threads)

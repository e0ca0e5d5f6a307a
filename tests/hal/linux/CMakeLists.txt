include(${PROJECT_SOURCE_DIR}/cmake/vcan_test.cmake)

# Linux HAL parts that need no CAN interface: error-frame decoding, timestamp conversion, clock,
# real-time set-up.
skid_add_test(hal_linux_tests
  SOURCES can_error_frame_test.cpp kernel_timestamp_test.cpp posix_clock_test.cpp realtime_test.cpp
  LIBS skid_hal_linux)

# SocketCanBus against a live vcan interface: built like the other test executables, but run by CTest
# only inside tools/with-vcan.
skid_test_executable(socketcan_tests SOURCES socketcan_bus_test.cpp LIBS skid_hal_linux)
skid_add_vcan_test(socketcan_tests IFACE vcan_hal COMMAND $<TARGET_FILE:socketcan_tests> -v)

# can-utils inside the vcan session: cansend's frame captured by candump.
skid_add_vcan_test(vcan_canutils_smoke IFACE vcan_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/canutils_smoke.sh)

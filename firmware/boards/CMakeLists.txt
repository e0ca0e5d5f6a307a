# Board entry points. Each board folder is added only for the target it runs on.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND CMAKE_CXX_COMPILER MATCHES "arm-none-eabi")
  if(SKID_BUILD_BAREMETAL_IMAGE)
    add_subdirectory(mps2)  # bare-metal test images (Cortex-M4F, Cortex-M3), run under qemu-system-arm
  endif()
elseif(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/linux/CMakeLists.txt)
    add_subdirectory(linux)  # skid-fw, the onboard computer's control node
  endif()
endif()

# The portable core: one library per layer, each linking only the layers below it (docs/architecture.md).
#   config <- math <- model <- trajectory <- control <- app
#   config, hal <- canopen <- app
# No OS headers, no heap, no exceptions, no RTTI; builds for the bare-metal target too. Includes are rooted at
# firmware/ ("model/friction.hpp"); tools/check-layers fails the build when a file includes a layer its own
# does not depend on (the dependencies below are the one statement of the layering).

set_property(GLOBAL PROPERTY SKID_CORE_LAYERS "")
# skid_core_layer(NAME [DEPENDS layer... ] [HAL] [SOURCES file...]): target skid_<NAME>; a layer without
# sources is an INTERFACE library. HAL: the layer may use the HAL interface (hal/can_frame.hpp, ...).
function(skid_core_layer name)
  cmake_parse_arguments(L "HAL" "" "DEPENDS;SOURCES" ${ARGN})
  set(_deps "")
  foreach(_d ${L_DEPENDS})
    list(APPEND _deps skid_${_d})
  endforeach()
  if(L_HAL)
    list(APPEND _deps skid_hal_iface)
  endif()
  if(L_SOURCES)
    add_library(skid_${name} STATIC ${L_SOURCES})
    target_include_directories(skid_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(skid_${name} PUBLIC Eigen3::Eigen ${_deps} PRIVATE skid_warnings skid_firmware_flags)
  else()
    add_library(skid_${name} INTERFACE)
    target_include_directories(skid_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(skid_${name} INTERFACE Eigen3::Eigen ${_deps})
  endif()
  set(_allowed ${L_DEPENDS})
  if(L_HAL)
    list(APPEND _allowed hal)
  endif()
  list(JOIN _allowed "," _allowed_text)
  set_property(GLOBAL APPEND PROPERTY SKID_CORE_LAYERS "${name}=${_allowed_text}")
endfunction()

skid_core_layer(config SOURCES config/param_table.cpp)
skid_core_layer(math DEPENDS config SOURCES math/fixed/q31_32.cpp)
skid_core_layer(model DEPENDS math)
skid_core_layer(trajectory DEPENDS model SOURCES trajectory/instantiations.cpp)
skid_core_layer(control DEPENDS trajectory
  SOURCES control/tracking_controller.cpp control/iol_instantiations.cpp control/dfl_instantiations.cpp
          control/backstepping_instantiations.cpp control/envelope_instantiations.cpp)
skid_core_layer(canopen DEPENDS config HAL
  SOURCES canopen/301/emcy.cpp canopen/301/heartbeat_consumer.cpp canopen/301/nmt.cpp
          canopen/301/object_dictionary.cpp canopen/301/pdo.cpp canopen/301/sdo.cpp canopen/301/sdo_client.cpp
          canopen/301/sdo_server.cpp canopen/301/sync.cpp canopen/402/cia402.cpp canopen/robot_bus_layout.cpp
          canopen/startup_sequencer.cpp)
skid_core_layer(app DEPENDS control canopen HAL
  SOURCES app/control_node.cpp app/realtime_loop.cpp app/robot_config.cpp app/stop_sequence.cpp app/supervisor.cpp)

# The whole core, for boards and tests.
add_library(skid_core INTERFACE)
target_link_libraries(skid_core INTERFACE skid_app)

# The layering check: part of every build that has python3 (and a CTest test, tests/CMakeLists.txt).
if(Python3_Interpreter_FOUND)
  get_property(_layers GLOBAL PROPERTY SKID_CORE_LAYERS)
  set(SKID_CHECK_LAYERS_COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-layers
      --root ${CMAKE_CURRENT_SOURCE_DIR} --layers ${_layers} CACHE INTERNAL "")
  file(GLOB_RECURSE _core_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER _core_files EXCLUDE REGEX "/boards/")
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layers.ok
    COMMAND ${SKID_CHECK_LAYERS_COMMAND}
    COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/layers.ok
    DEPENDS ${_core_files} ${PROJECT_SOURCE_DIR}/tools/check-layers
    COMMENT "Checking the layering of the core (tools/check-layers)"
    VERBATIM)
  add_custom_target(skid_check_layers ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/layers.ok)
endif()

# Board entry points (Linux onboard computer, Cortex-M test image).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/boards/CMakeLists.txt)
  add_subdirectory(boards)
endif()

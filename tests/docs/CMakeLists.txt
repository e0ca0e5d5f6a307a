include(${PROJECT_SOURCE_DIR}/cmake/vcan_test.cmake)

# docs/skid.dbc decodes a capture of a host-in-the-loop run (canmatrix, python3-canmatrix) and agrees with
# skid-fw's control CSV (0.25 s of paper-poly, one row per cycle: two heartbeat periods).
if(TARGET skid-sim AND TARGET skid-fw AND TARGET skid-plant)
  skid_add_vcan_test(dbc_decodes_capture IFACE vcan_dbc TIMEOUT 300
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dbc_capture.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw> $<TARGET_FILE:skid-plant>
            ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml ${PROJECT_SOURCE_DIR}/docs/skid.dbc 0.25
    LABELS hil docs)
endif()

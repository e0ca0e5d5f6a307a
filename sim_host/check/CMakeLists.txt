# Checks of a scenario before it runs (skid-sim check): the reference against the vehicle's envelope, and the
# IOL gains' margins along it.
add_library(skid_check STATIC reference_check.cpp gain_check.cpp)
target_include_directories(skid_check PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_check PUBLIC skid_scenario skid_plant skid_core PRIVATE skid_warnings)

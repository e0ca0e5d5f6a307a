find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint (dopri5_integrator.cpp reference_path.cpp)
add_library(skid_plant STATIC terrain.cpp plant.cpp robot_plant.cpp dopri5_integrator.cpp reference_path.cpp)
target_include_directories(skid_plant PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_plant PUBLIC skid_core PRIVATE Boost::headers skid_warnings)

# Benchmarks: figures only, no thresholds (bench/run-bench).
find_package(benchmark REQUIRED)
add_executable(control_step_bench control_step_bench.cpp)
target_compile_definitions(control_step_bench PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(control_step_bench PRIVATE skid_sim benchmark::benchmark skid_warnings)
add_executable(control_step_count control_step_count.cpp)
target_link_libraries(control_step_count PRIVATE skid_core skid_warnings)

# Host-in-the-loop figures (bench/run-hil-bench): in-process lock-step cycles/s and counted bus load.
# The vcan figures (lock-step over SocketCAN, real-time jitter) come from skid-fw itself, run by the script.
add_executable(hil_lockstep_bench hil_lockstep_bench.cpp)
target_compile_definitions(hil_lockstep_bench PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hil_lockstep_bench PRIVATE skid_sim skid_emu skid_inmemory_bus skid_hal_lockstep skid_warnings)

# Firmware mode's plant integrators: truth error against RK4 at 1e-5 s, steps per period, throughput per core.
add_executable(plant_integrator_bench plant_integrator_bench.cpp)
target_compile_definitions(plant_integrator_bench PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(plant_integrator_bench PRIVATE skid_sim skid_emu skid_inmemory_bus skid_hal_lockstep skid_warnings)

foreach(b control_step_bench control_step_count hil_lockstep_bench plant_integrator_bench)
  skid_link_time_optimized(${b})
endforeach()

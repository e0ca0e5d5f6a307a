# Link-time optimisation of the host's simulation executables (skid-sim, skid-fw, skid-plant, the benches).
# A firmware-mode cycle crosses library boundaries many times (plant, emulated drives, bus, control node), and
# LTO inlines across them: about 10 % on bench/plant_integrator_bench. The objects are fat (machine code beside
# the LTO bytecode), so everything else, the unit tests among them, links them as ordinary objects (-fno-lto)
# at no extra link time. Results do not change: -ffp-contract=off (cmake/warnings.cmake) leaves no contraction that
# inlining could create, so LTO and non-LTO binaries compute bit-identical numbers.
# Active for GCC Release host builds without sanitizers; elsewhere skid_link_time_optimized() does nothing.
option(SKID_LTO "Link the simulation executables with link-time optimisation (GCC Release host builds)" ON)
set(SKID_LTO_ACTIVE OFF)
if(SKID_LTO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE STREQUAL "Release"
   AND NOT SKID_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  set(SKID_LTO_ACTIVE ON)
  add_compile_options(-flto=auto -ffat-lto-objects)
  # GCC links objects that carry bytecode with LTO unless told not to: -fno-lto for every target but the marked.
  add_link_options($<IF:$<BOOL:$<TARGET_PROPERTY:SKID_LINK_TIME_OPTIMIZED>>,-flto=auto,-fno-lto>)
  # gcc-ar / gcc-ranlib index the bytecode symbols of the archives for the LTO links.
  set(CMAKE_AR "${CMAKE_CXX_COMPILER_AR}")
  set(CMAKE_RANLIB "${CMAKE_CXX_COMPILER_RANLIB}")
endif()

function(skid_link_time_optimized target)
  if(SKID_LTO_ACTIVE)
    set_target_properties(${target} PROPERTIES SKID_LINK_TIME_OPTIMIZED ON)
  endif()
endfunction()

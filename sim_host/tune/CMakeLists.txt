# skid-sim tune: the gains searched with NLopt's C++ API (Debian libnlopt-cxx-dev: nlopt.hpp over libnlopt_cxx).
# Built where NLopt is found (the host; a cross build without the target's NLopt builds skid-sim without `tune`).
find_package(NLopt QUIET CONFIG)
find_path(SKID_NLOPT_HPP_DIR nlopt.hpp)
if(TARGET NLopt::nlopt_cxx)
  set(_nlopt NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(_nlopt NLopt::nlopt)  # the C library's config found first; nlopt.hpp wraps the C API
endif()
if(_nlopt AND SKID_NLOPT_HPP_DIR)
  add_library(skid_tune STATIC tune.cpp)
  target_include_directories(skid_tune PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
  target_link_libraries(skid_tune PUBLIC skid_sim skid_check PRIVATE ${_nlopt} skid_warnings)
  set(SKID_HAVE_TUNE ON PARENT_SCOPE)
elseif(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "NLopt's C++ API not found: apt-get install libnlopt-cxx-dev (tools/install-deps)")
else()
  message(STATUS "NLopt not found for ${CMAKE_SYSTEM_PROCESSOR}: skid-sim is built without `tune`")
endif()

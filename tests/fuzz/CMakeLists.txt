# libFuzzer targets (docs/fuzzing.md), built by the `fuzz` preset: clang with -fsanitize=fuzzer,address,undefined
# (the whole tree is compiled with -fsanitize=fuzzer-no-link for coverage, see the top-level CMakeLists.txt).
# Each target gets a CTest entry that runs it on its seed corpus (tests/fuzz/corpus/<name>) for a number of
# executions (-runs: the target's RUNS times SKID_FUZZ_RUNS_SCALE) under ASan + UBSan; a crash, a leak, an UBSan
# report or a failed invariant fails the test. New inputs found go to a scratch corpus in the build tree, never
# into the repository. The run counts are chosen so that each entry takes some 10 to 30 s on one core.
set(SKID_FUZZ_RUNS_SCALE 1 CACHE STRING "Factor on each fuzz CTest entry's number of executions (-runs)")

set(_corpus_root ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# skid_add_fuzzer(NAME RUNS n SOURCES... LIBS ...)
function(skid_add_fuzzer name)
  cmake_parse_arguments(F "" "RUNS" "SOURCES;LIBS" ${ARGN})
  math(EXPR _runs "${F_RUNS} * ${SKID_FUZZ_RUNS_SCALE}")
  add_executable(${name} ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sim_host)
  target_link_libraries(${name} PRIVATE ${F_LIBS} skid_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(_scratch ${CMAKE_CURRENT_BINARY_DIR}/corpus-found/${name})
  file(MAKE_DIRECTORY ${_scratch})
  # -rss_limit_mb: a finding if an input takes more memory than this (the parsers' limits are the bound).
  add_test(NAME fuzz_${name}
           COMMAND ${name} -runs=${_runs} -seed=1 -rss_limit_mb=1024 -timeout=10
                   -print_final_stats=1 ${_scratch} ${_corpus_root}/${name})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS "fuzz" TIMEOUT 600
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

skid_add_fuzzer(canopen_decoders RUNS 50000 SOURCES canopen_decoders_fuzz.cpp LIBS skid_core)
skid_add_fuzzer(sdo RUNS 400000 SOURCES sdo_fuzz.cpp LIBS skid_core)
skid_add_fuzzer(control_node RUNS 100 SOURCES control_node_fuzz.cpp LIBS skid_emu skid_sim)
skid_add_fuzzer(emulated_drives RUNS 600 SOURCES emulated_drives_fuzz.cpp LIBS skid_emu skid_sim)
skid_add_fuzzer(scenario_parser RUNS 3000 SOURCES scenario_parser_fuzz.cpp LIBS skid_scenario skid_config_file)
skid_add_fuzzer(robot_file_parser RUNS 4000 SOURCES robot_file_parser_fuzz.cpp LIBS skid_config_file)

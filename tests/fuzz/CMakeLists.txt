# The libFuzzer harnesses (GNC_FUZZ, clang) and the unit tests run under AddressSanitizer and
# UndefinedBehaviorSanitizer (GNC_SANITIZE or GNC_FUZZ): one sanitized build tree serves both
# (docs/testing.md). Seeds: corpus/<harness>/ (real inputs); reproducers of fixed bugs:
# regressions/<harness>/; dictionaries: dict/<harness>.dict. Each harness also runs as a CTest
# test over its seeds and reproducers (label fuzz_regression); scripts/fuzz.sh fuzzes.
if(NOT (GNC_SANITIZE OR GNC_FUZZ))
  return()
endif()

# The unit-test executables of the sanitized run (label sanitized): the fast ones that run in one
# process and need no QEMU, node processes or campaign launches. gnc_nodes_unit_tests and
# gnc_ocp_tests also run in one process but take minutes under the sanitizers (closed loops,
# Ipopt solves), so CI leaves them out. Targets in folders added later resolve at generate time.
set(GNC_SANITIZED_TESTS
  gnc_entry_tests
  gnc_feedback_law_tests
  gnc_guidance_tests
  gnc_leon2_host_tests
  gnc_mcap_tests
  gnc_models_tests
  gnc_navigation_tests
  gnc_plot_tests
  gnc_predictor_corrector_tests
  gnc_random_tests
  gnc_scenario_tests
  gnc_sensitivity_tests
  gnc_sim_tests
  gnc_trajectory_update_tests
  gnc_wire_tests)
# The sanitizers' run-time options, for the tests here and (sanitizer_env.sh in the build tree)
# for scripts/fuzz.sh.
set(GNC_SANITIZER_ENV
  "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
  "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
list(TRANSFORM GNC_SANITIZER_ENV PREPEND "export " OUTPUT_VARIABLE env_lines)
list(JOIN env_lines "\n" env_text)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/sanitizer_env.sh CONTENT "${env_text}\n")

# The harnesses: gnc_fuzz_<name> from <name>_fuzz.cpp, linking GNC_FUZZ_LIBS_<name>, fuzzed with
# dict/<GNC_FUZZ_DICT_<name>>.dict and inputs of at most GNC_FUZZ_MAX_LEN_<name> bytes, seeded
# from the folders GNC_FUZZ_SEEDS_<name> of the repository (corpus/: make_seeds.sh).
set(GNC_FUZZ_HARNESSES scenario atmosphere_csv aero_csv wind_csv catalog mcap_reader mcap_recover wire_frames guest)

set(GNC_FUZZ_LIBS_scenario gnc_scenario gnc_nodes)
set(GNC_FUZZ_SEEDS_scenario scenarios tests/runtime/scenario/data)
set(GNC_FUZZ_DICT_scenario scenario)
set(GNC_FUZZ_MAX_LEN_scenario 16384)

foreach(name atmosphere_csv aero_csv wind_csv)
  set(GNC_FUZZ_SEEDS_${name} tests/fuzz/corpus/${name} tests/runtime/scenario/data/tables)
  set(GNC_FUZZ_DICT_${name} csv)
  set(GNC_FUZZ_MAX_LEN_${name} 8192)
endforeach()
set(GNC_FUZZ_LIBS_atmosphere_csv gnc_models_io)
set(GNC_FUZZ_LIBS_aero_csv gnc_models_io)
set(GNC_FUZZ_LIBS_wind_csv gnc_sim)

set(GNC_FUZZ_LIBS_catalog gnc_feedback_law gnc_wire)
set(GNC_FUZZ_SEEDS_catalog tests/fuzz/corpus/catalog)
set(GNC_FUZZ_DICT_catalog catalog)
set(GNC_FUZZ_MAX_LEN_catalog 16384)

foreach(name mcap_reader mcap_recover)
  set(GNC_FUZZ_LIBS_${name} gnc_mcap)
  set(GNC_FUZZ_SEEDS_${name} tests/fuzz/corpus/mcap)
  set(GNC_FUZZ_DICT_${name} mcap)
  set(GNC_FUZZ_MAX_LEN_${name} 32768)
endforeach()

set(GNC_FUZZ_LIBS_wire_frames gnc_wire)
set(GNC_FUZZ_LIBS_guest gnc_guest gnc_wire)
foreach(name wire_frames guest)
  set(GNC_FUZZ_SEEDS_${name} tests/fuzz/corpus/link)
  set(GNC_FUZZ_DICT_${name} wire)
endforeach()
set(GNC_FUZZ_MAX_LEN_wire_frames 32768)
set(GNC_FUZZ_MAX_LEN_guest 65536)

add_custom_target(gnc_sanitized)
foreach(exe ${GNC_SANITIZED_TESTS})
  add_test(NAME sanitized.${exe} COMMAND ${exe})
  set_tests_properties(sanitized.${exe} PROPERTIES LABELS sanitized TIMEOUT 900 ENVIRONMENT "${GNC_SANITIZER_ENV}")
  add_dependencies(gnc_sanitized ${exe})
endforeach()

if(NOT GNC_FUZZ)
  return()
endif()
# fuzz_harnesses.txt in the build tree tells scripts/fuzz.sh what to run: one line per harness,
# "NAME BINARY DICT MAX_LEN REGRESSIONS SEEDS...".
set(manifest "")
foreach(name ${GNC_FUZZ_HARNESSES})
  add_executable(gnc_fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(gnc_fuzz_${name} PRIVATE ${GNC_FUZZ_LIBS_${name}})
  target_link_options(gnc_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(gnc_fuzz_${name} PRIVATE GNC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(seeds "")
  foreach(dir ${GNC_FUZZ_SEEDS_${name}})
    list(APPEND seeds ${CMAKE_SOURCE_DIR}/${dir})
  endforeach()
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  add_test(NAME fuzz_regression.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_inputs.sh $<TARGET_FILE:gnc_fuzz_${name}> ${regressions} ${seeds})
  set_tests_properties(fuzz_regression.${name} PROPERTIES LABELS fuzz_regression TIMEOUT 300
    ENVIRONMENT "${GNC_SANITIZER_ENV}")
  add_dependencies(gnc_sanitized gnc_fuzz_${name})
  list(JOIN seeds " " seed_text)
  string(APPEND manifest "${name} $<TARGET_FILE:gnc_fuzz_${name}> ${CMAKE_CURRENT_SOURCE_DIR}/dict/${GNC_FUZZ_DICT_${name}}.dict "
         "${GNC_FUZZ_MAX_LEN_${name}} ${regressions} ${seed_text}\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/fuzz_harnesses.txt CONTENT "${manifest}")

# The seed writer of make_seeds.sh (built with the harnesses so that it keeps compiling).
add_executable(gnc_fuzz_seeds seeds_main.cpp)
target_link_libraries(gnc_fuzz_seeds PRIVATE gnc_feedback_law gnc_mcap gnc_models gnc_sim gnc_wire)
add_dependencies(gnc_sanitized gnc_fuzz_seeds)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

add_library(tt_support STATIC support/tt.c)
target_include_directories(tt_support PUBLIC support)
# the A319 fixture is read with the scenario layer, privately: a test sees only its own layer's headers
target_link_libraries(tt_support PUBLIC ts_core PkgConfig::CMOCKA PRIVATE tsc_scenario)
target_compile_definitions(tt_support PRIVATE TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
taxisim_target_defaults(tt_support)

# One test program per module: tests/test_<module>.c, linked with its own layer only (and so the
# layers below it), so that a test that reaches upwards does not build.
function(taxisim_unit_test module layer)
  add_executable(test_${module} test_${module}.c)
  target_link_libraries(test_${module} PRIVATE tt_support ${layer})
  target_compile_definitions(test_${module} PRIVATE TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    TT_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  taxisim_target_defaults(test_${module})
  add_test(NAME ${module} COMMAND test_${module})
endfunction()

foreach(m ts_atmosphere ts_thrust ts_tyre ts_runway ts_brake ts_loads ts_gear ts_schedule ts_dynamics ts_sim ts_stats
          ts_wind ts_aero ts_steer
          ts_trajectory ts_fields ts_utf8 ts_rng ts_pavement ts_excursion ts_pilot ts_turning)
  taxisim_unit_test(${m} ts_core)
endforeach()
# the scenario tests' shared fixture (tests/support/tt_scenario.c), for tests of the scenario layer
add_library(tt_scenario STATIC support/tt_scenario.c)
target_include_directories(tt_scenario PUBLIC support)
target_link_libraries(tt_scenario PUBLIC tt_support tsc_scenario)
taxisim_target_defaults(tt_scenario)
foreach(m tsc_value tsc_ini tsc_assets tsc_aircraft tsc_scenario tsc_lateral tsc_outline tsc_render tsc_plan tsc_airport
          tsc_pilot)
  taxisim_unit_test(${m} tsc_scenario)
endforeach()
target_link_libraries(test_tsc_scenario PRIVATE tt_scenario)
target_link_libraries(test_tsc_lateral PRIVATE tt_scenario)
foreach(m tsv_scene tsv_camera tsv_ground tsv_aircraft tsv_hud tsv_charts tsv_plot tsv_heatmap tsv_frame tsv_layout
          tsv_pavement tsv_swept tsv_excursion)
  taxisim_unit_test(${m} tsv_scene)
endforeach()
foreach(m tsr_context tsr_font tsr_renderer)
  taxisim_unit_test(${m} tsr_render)
endforeach()
foreach(m tso_file tso_csv tso_summary tso_png tso_sink tso_frames tso_video tso_acmi)
  taxisim_unit_test(${m} tso_output)
endforeach()
# zlib (libpng's own dependency) as the reference the PNG frame default must not be larger than
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
target_link_libraries(test_tso_png PRIVATE PkgConfig::ZLIB)
foreach(m tsd_diff tsd_set)
  taxisim_unit_test(${m} tsd_imgdiff)
endforeach()
# the pipeline and what crosses every layer: the paper's cases, the golden frames, fault injection
foreach(m tsp_timeline tsp_show tsp_simulate tsp_render tsp_run tsp_plot tsp_sweep tsp_sweep_plot tsp_results paper_cases physics_cases
          physics3_cases faults_alloc)
  taxisim_unit_test(${m} tsp_pipeline)
endforeach()
taxisim_unit_test(render_golden "tsp_pipeline;tsd_imgdiff")
taxisim_unit_test(cli_opts cli_opts)
taxisim_unit_test(cli_progress cli_progress)

# Video: decoded frames against the PNG frames, then the CLI's video behaviour end to end.
add_executable(test_video_frames test_video_frames.c)
target_link_libraries(test_video_frames PRIVATE tt_support tso_output)
target_compile_definitions(test_video_frames PRIVATE TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
taxisim_target_defaults(test_video_frames)
add_test(NAME video_frames COMMAND test_video_frames $<TARGET_FILE:taxisim>)
add_test(NAME video COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_video.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
# it times how fast an interrupt stops a run: alone, so that other tests do not take its cores
set_tests_properties(video PROPERTIES RUN_SERIAL TRUE)

add_test(NAME cards COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cards.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME plot COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_plot.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME airport COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_airport.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME compare COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_compare.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME layout_goldens COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_layout_goldens.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME physics3_goldens COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_physics3_goldens.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME diff COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_diff.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME sweep COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_sweep.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})

add_test(NAME faults COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_faults.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
set_tests_properties(faults PROPERTIES SKIP_RETURN_CODE 77)

# valgrind cannot run a binary built with AddressSanitizer: the normal build only
if(NOT TAXISIM_SANITIZE AND NOT TAXISIM_FUZZ)
  add_test(NAME valgrind COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_valgrind.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
endif()

add_subdirectory(fuzz)

# What users do to outputs and options (special files, umask, -j, stale outputs, pipes, options).
add_test(NAME robustness COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_robustness.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})

# The command line, end to end: exit codes, messages, no partial outputs, determinism.
add_test(NAME cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})

# In the sanitizer build every test runs with the suppressions for third-party leaks and stops at
# the first error.
if(TAXISIM_SANITIZE)
  get_property(all_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${all_tests} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp:print_suppressions=0;ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# The VMCG table generator (scripts/vmcg_table.sh) on three failure speeds: the VMCG it reports lies
# in the notes' 100-120 kt band (physics-notes-2 10.10), as test_physics3_cases finds in memory
add_test(NAME vmcg_table COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/vmcg_table.sh $<TARGET_FILE:taxisim>
         ${PROJECT_SOURCE_DIR}/scenarios/engine_failure_takeoff.ini 100 110 120)
set_tests_properties(vmcg_table PROPERTIES PASS_REGULAR_EXPRESSION "VMCG \\(lowest V_EF listed within 9\\.14 m\\): 1[12]0 kt")

find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

add_library(tt_support STATIC support/tt.c)
target_include_directories(tt_support PUBLIC support)
target_link_libraries(tt_support PUBLIC ts_core tsc_scenario PkgConfig::CMOCKA)
target_compile_definitions(tt_support PRIVATE TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
taxisim_target_defaults(tt_support)

# One test program per module: tests/test_<module>.c
function(taxisim_unit_test module)
  add_executable(test_${module} test_${module}.c)
  target_link_libraries(test_${module} PRIVATE tt_support tso_output ts_core tsc_scenario tsv_scene tsr_render tsd_imgdiff cli_view)
  target_compile_definitions(test_${module} PRIVATE TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    TT_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  taxisim_target_defaults(test_${module})
  add_test(NAME ${module} COMMAND test_${module})
endfunction()

foreach(m ts_atmosphere ts_thrust ts_tyre ts_runway ts_brake ts_loads ts_gear ts_schedule ts_dynamics ts_sim ts_stats ts_trajectory
          tsc_value tsc_ini tsc_assets tsc_aircraft tsc_scenario tsc_outline
          tsv_scene tsv_camera tsv_ground tsv_aircraft tsv_hud tsv_charts tsv_plot tsv_frame
          tsr_context tsr_font tsr_renderer
          tso_file tso_csv tso_summary tso_png tso_frames tso_video tso_acmi
          tsd_diff
          paper_cases physics_cases render_golden faults_alloc)
  taxisim_unit_test(${m})
endforeach()

# Video: decoded frames against the PNG frames, then the CLI's video behaviour end to end.
add_executable(test_video_frames test_video_frames.c)
target_link_libraries(test_video_frames PRIVATE tt_support tso_output)
target_compile_definitions(test_video_frames PRIVATE TT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
taxisim_target_defaults(test_video_frames)
add_test(NAME video_frames COMMAND test_video_frames $<TARGET_FILE:taxisim>)
add_test(NAME video COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_video.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})

add_test(NAME cards COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cards.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME plot COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_plot.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME compare COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_compare.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
add_test(NAME diff COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_diff.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})

add_test(NAME faults COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_faults.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
set_tests_properties(faults PROPERTIES SKIP_RETURN_CODE 77)

# valgrind cannot run a binary built with AddressSanitizer: the normal build only
if(NOT TAXISIM_SANITIZE AND NOT TAXISIM_FUZZ)
  add_test(NAME valgrind COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_valgrind.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})
endif()

add_subdirectory(fuzz)

# The command line, end to end: exit codes, messages, no partial outputs, determinism.
add_test(NAME cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:taxisim> ${PROJECT_SOURCE_DIR})

# In the sanitizer build every test runs with the suppressions for third-party leaks and stops at
# the first error.
if(TAXISIM_SANITIZE)
  get_property(all_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${all_tests} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp:print_suppressions=0;ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# Fuzzing. Every build replays the corpus (the seeds and every crash ever found) through each
# harness; with TAXISIM_FUZZ=ON and clang, the libFuzzer binaries are built too (scripts/fuzz.sh).
set(FUZZ_LIBS tsc_scenario tso_output ts_core)
foreach(h scenario schedule png plan)
  file(GLOB corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h}/*)
  add_executable(fuzz_replay_${h} fuzz_${h}.c replay.c)
  target_link_libraries(fuzz_replay_${h} PRIVATE ${FUZZ_LIBS})
  target_compile_definitions(fuzz_replay_${h} PRIVATE FUZZ_ASSETS="${PROJECT_SOURCE_DIR}/assets"
                                                      FUZZ_SWEEPS="${PROJECT_SOURCE_DIR}/sweeps")
  taxisim_target_defaults(fuzz_replay_${h})
  add_test(NAME fuzz_corpus_${h} COMMAND fuzz_replay_${h} ${corpus})
  if(TAXISIM_FUZZ)
    add_executable(fuzz_${h} fuzz_${h}.c)
    target_link_libraries(fuzz_${h} PRIVATE ${FUZZ_LIBS})
    target_compile_definitions(fuzz_${h} PRIVATE FUZZ_ASSETS="${PROJECT_SOURCE_DIR}/assets"
                                                 FUZZ_SWEEPS="${PROJECT_SOURCE_DIR}/sweeps")
    target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

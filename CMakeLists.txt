cmake_minimum_required(VERSION 3.25)
project(taxisim VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TAXISIM_WERROR "Treat warnings as errors (the test build turns this on)" OFF)
option(TAXISIM_TESTS "Build the test suite" ON)
option(TAXISIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

option(TAXISIM_FUZZ "Build the libFuzzer harnesses (clang; scripts/fuzz.sh)" OFF)
if(TAXISIM_FUZZ)
  # the libraries are instrumented for coverage and checked by ASan and UBSan; the harnesses add libFuzzer
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TAXISIM_SANITIZE)
  # every undefined-behaviour report is fatal, so that ctest sees it
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
find_package(Threads REQUIRED)
# GL, OSMesa and EGL are loaded at run time (src/render); only their headers are needed here.
find_path(GL_CORE_INCLUDE GL/glcorearb.h REQUIRED)
find_path(OSMESA_INCLUDE GL/osmesa.h REQUIRED)
find_path(EGL_INCLUDE EGL/egl.h REQUIRED)

set(TAXISIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(TAXISIM_WERROR)
  list(APPEND TAXISIM_WARNINGS -Werror)
endif()

function(taxisim_target_defaults tgt)
  target_compile_options(${tgt} PRIVATE ${TAXISIM_WARNINGS})
  # POSIX interfaces (mkstemp, fsync, strdup) are used at the edges only.
  target_compile_definitions(${tgt} PRIVATE _POSIX_C_SOURCE=200809L)
endfunction()

# --- core: pure physics, libm + GSL only -------------------------------------------------------
add_library(ts_core STATIC
  src/core/ts_atmosphere.c
  src/core/ts_aero.c
  src/core/ts_steer.c
  src/core/ts_wind.c
  src/core/ts_thrust.c
  src/core/ts_tyre.c
  src/core/ts_runway.c
  src/core/ts_brake.c
  src/core/ts_loads.c
  src/core/ts_gear.c
  src/core/ts_schedule.c
  src/core/ts_model.c
  src/core/ts_dynamics.c
  src/core/ts_sim.c
  src/core/ts_stats.c
  src/core/ts_trajectory.c
  src/core/ts_outline.c
  src/core/ts_fields.c
  src/core/ts_camera.c
  src/core/ts_alloc.c
  src/core/ts_utf8.c
  src/core/ts_rng.c
  src/core/ts_pavement.c
  src/core/ts_pilot.c
  src/core/ts_excursion.c
  src/core/ts_turning.c)
target_include_directories(ts_core PUBLIC src/core)
target_link_libraries(ts_core PUBLIC PkgConfig::GSL m)
taxisim_target_defaults(ts_core)

# --- scenario: aircraft and scenario files -> validated ts_model -----------------------------------
add_library(tsc_scenario STATIC
  src/scenario/tsc_error.c
  src/scenario/tsc_ini.c
  src/scenario/tsc_value.c
  src/scenario/tsc_assets.c
  src/scenario/tsc_aircraft.c
  src/scenario/tsc_outline.c
  src/scenario/tsc_render.c
  src/scenario/tsc_scenario.c
  src/scenario/tsc_plan.c
  src/scenario/tsc_lateral.c
  src/scenario/tsc_airport.c
  src/scenario/tsc_pilot.c)
target_include_directories(tsc_scenario PUBLIC src/scenario)
target_link_libraries(tsc_scenario PUBLIC ts_core PkgConfig::INIH PkgConfig::CJSON)
target_compile_definitions(tsc_scenario PRIVATE
  TAXISIM_INSTALL_ASSETS="${CMAKE_INSTALL_FULL_DATADIR}/taxisim"
  TAXISIM_SOURCE_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/assets")
taxisim_target_defaults(tsc_scenario)

# --- scene: abstract frames (triangles and text in world metres and pixels) ----------------------------
add_library(tsv_scene STATIC
  src/scene/tsv_scene.c
  src/scene/tsv_camera.c
  src/scene/tsv_ground.c
  src/scene/tsv_aircraft.c
  src/scene/tsv_hud.c
  src/scene/tsv_charts.c
  src/scene/tsv_plot.c
  src/scene/tsv_heatmap.c
  src/scene/tsv_layout.c
  src/scene/tsv_frame.c
  src/scene/tsv_pavement.c
  src/scene/tsv_swept.c
  src/scene/tsv_excursion.c)
target_include_directories(tsv_scene PUBLIC src/scene)
target_link_libraries(tsv_scene PUBLIC ts_core)
taxisim_target_defaults(tsv_scene)

# --- render: GL context backends, shaders, glyph atlas, framebuffer, readback --------------------------
file(GLOB TAXISIM_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*)
set(TAXISIM_SHADER_C ${CMAKE_CURRENT_BINARY_DIR}/generated/tsr_shaders.c)
add_custom_command(OUTPUT ${TAXISIM_SHADER_C}
  COMMAND ${CMAKE_COMMAND} -DOUT=${TAXISIM_SHADER_C} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${TAXISIM_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)
add_library(tsr_render STATIC
  src/render/tsr_gl.c
  src/render/tsr_context.c
  src/render/tsr_ctx_osmesa.c
  src/render/tsr_ctx_egl.c
  src/render/tsr_font.c
  src/render/tsr_renderer.c
  ${TAXISIM_SHADER_C})
target_include_directories(tsr_render PUBLIC src/render ${GL_CORE_INCLUDE} ${OSMESA_INCLUDE} ${EGL_INCLUDE})
target_link_libraries(tsr_render PUBLIC tsv_scene PkgConfig::FREETYPE PkgConfig::FONTCONFIG ${CMAKE_DL_LIBS})
taxisim_target_defaults(tsr_render)

# --- output: CSV, JSON summary, PNG (libpng around libdeflate), frame pipeline, atomic files ---------------------------------------
add_library(tso_output STATIC
  src/output/tso_file.c
  src/output/tso_csv.c
  src/output/tso_summary.c
  src/output/tso_png.c
  src/output/tso_sink.c
  src/output/tso_frames.c
  src/output/tso_spawn.c
  src/output/tso_video.c
  src/output/tso_decode.c
  src/output/tso_acmi.c)
# posix_spawn_file_actions_addclosefrom_np and mkostemp: GNU extensions, used to keep every
# descriptor out of the ffmpeg child
set_source_files_properties(src/output/tso_spawn.c src/output/tso_file.c src/output/tso_png.c PROPERTIES COMPILE_DEFINITIONS _GNU_SOURCE)
# MAP_ANONYMOUS (the -j progress table shared with the children) and TIOCGWINSZ are BSD/SVID names
set_source_files_properties(src/pipeline/tsp_run.c src/cli/cli_progress.c PROPERTIES COMPILE_DEFINITIONS _DEFAULT_SOURCE)
target_include_directories(tso_output PUBLIC src/output)
target_link_libraries(tso_output PUBLIC ts_core PkgConfig::CJSON PkgConfig::PNG PkgConfig::DEFLATE Threads::Threads)
taxisim_target_defaults(tso_output)

# --- imgdiff: perceptual comparison (pixelmatch's algorithm) and sets of images (files, folders, videos)
add_library(tsd_imgdiff STATIC src/imgdiff/tsd_diff.c src/imgdiff/tsd_set.c src/imgdiff/tsd_report.c)
target_include_directories(tsd_imgdiff PUBLIC src/imgdiff)
target_link_libraries(tsd_imgdiff PUBLIC tso_output PkgConfig::CJSON Threads::Threads m)
taxisim_target_defaults(tsd_imgdiff)

# --- pipeline: scenario -> trajectory -> files, frames, video; every layer but the CLI ----------------
add_library(tsp_pipeline STATIC
  src/pipeline/tsp_timeline.c
  src/pipeline/tsp_show.c
  src/pipeline/tsp_simulate.c
  src/pipeline/tsp_render.c
  src/pipeline/tsp_run.c
  src/pipeline/tsp_plot.c
  src/pipeline/tsp_sweep.c
  src/pipeline/tsp_sweep_merge.c
  src/pipeline/tsp_sweep_plot.c
  src/pipeline/tsp_results.c)
target_include_directories(tsp_pipeline PUBLIC src/pipeline)
target_link_libraries(tsp_pipeline PUBLIC ts_core tsc_scenario tsv_scene tsr_render tso_output)
taxisim_target_defaults(tsp_pipeline)

# --- command line: parsing, help and dispatch -----------------------------------------------------------
add_library(cli_opts STATIC src/cli/cli_opts.c)
target_include_directories(cli_opts PUBLIC src/cli)
taxisim_target_defaults(cli_opts)
add_library(cli_progress STATIC src/cli/cli_progress.c)
target_include_directories(cli_progress PUBLIC src/cli)
target_link_libraries(cli_progress PUBLIC tsp_pipeline)
taxisim_target_defaults(cli_progress)

add_executable(taxisim
  src/cli/main.c
  src/cli/cli_simulate.c
  src/cli/cli_run.c
  src/cli/cli_diff.c
  src/cli/cli_plot.c
  src/cli/cli_sweep.c)
target_include_directories(taxisim PRIVATE src/cli)
target_compile_definitions(taxisim PRIVATE TAXISIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(taxisim PRIVATE cli_opts cli_progress tsp_pipeline tsd_imgdiff)
taxisim_target_defaults(taxisim)

install(TARGETS taxisim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/taxisim)

if(TAXISIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Benchmarks print figures; they are not tests (bench/README in the README's performance section).
add_executable(bench_render bench/bench_render.c)
target_link_libraries(bench_render PRIVATE tsp_pipeline)
target_compile_definitions(bench_render PRIVATE BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
taxisim_target_defaults(bench_render)
add_executable(bench_physics bench/bench_physics.c)
target_link_libraries(bench_physics PRIVATE ts_core tsc_scenario)
target_compile_definitions(bench_physics PRIVATE BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_physics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
taxisim_target_defaults(bench_physics)
add_executable(bench_diff bench/bench_diff.c)
target_link_libraries(bench_diff PRIVATE tsp_pipeline tsd_imgdiff)
target_compile_definitions(bench_diff PRIVATE BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_diff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
taxisim_target_defaults(bench_diff)
add_executable(bench_sweep bench/bench_sweep.c)
target_link_libraries(bench_sweep PRIVATE tsp_pipeline)
target_compile_definitions(bench_sweep PRIVATE BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
taxisim_target_defaults(bench_sweep)

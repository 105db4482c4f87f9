cmake_minimum_required(VERSION 3.25)
project(clm VERSION 0.1.0 LANGUAGES CXX)

# clm: exact planner and verifier for mapping ahead of a moving vehicle.
# Layers, and the only direction their dependencies point:
#   geometry -> planner -> proofs -> app, and parallel (forked worker
#   processes, no geometry) below proofs and app

# Tests and benchmarks only when clm is the project being built, not when a
# parent project pulls it in with add_subdirectory or FetchContent.
option(CLM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(CLM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(CLM_CGAL_CHECKS "Keep CGAL's own assertions (slow; for debugging exact-geometry misuse)" OFF)
option(CLM_BUILD_PYTHON "Build the Python module (pybind11) when pybind11 is found" ON)
option(CLM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLM_FUZZ "Build the libFuzzer targets and run each for CLM_FUZZ_SECONDS in the tests (clang; implies CLM_SANITIZE)" OFF)
set(CLM_FUZZ_SECONDS 12 CACHE STRING "Seconds each fuzz target runs in the test suite")
# Under the sanitizers: the suite without the tests of more than 5 s in the
# release build, and without those of more than 40 s instrumented (measured
# from a clean clone, docs/hardening.md), which repeat over many scenarios,
# speeds or searches what the rest runs once; the two nearly-half-turn
# verifications (54 s of CPU in the release build) run instrumented as fuzz
# seeds, spatially.
set(CLM_SANITIZE_TEST_FILTER
    "-ReportProperties*:Theorem3.*:FailureTimeline.*:TeamPlanners.LanesAreGapFreeOnEveryScenario:Team.TwoHalves*:Team.Swapping*:TimelineCommand.Json*:TemporalVerifier.Workers*:SweepCommand.WorkerProcesses*:TeamCommand.MinUavs*:TemporalVerifier.BruteForceOnACurvedPath*:Scenarios/TemporalDenseGrid.*:TemporalVerifier.StraightLeastSpeedMatchesTheClosedForm:TemporalVerifier.FarAheadIsCompleteAndGapsAreNeverComplete:TemporalVerifier.HorizonAtMostHalfAFootprintDefeatsEverySpeed:TemporalVerifier.BruteForceSamplesAgreeWithTheLateArea:TemporalVerifier.CoverageDoesNotDecreaseWithSpeed:PlannerHarness.EveryPlannerOnEveryScenario:MinSpeed.BracketEndsAreShortDecimalsWhenTheStartIsAThird:SweepPlot.*:TimelineCommand.CsvHasOneRowPerEventAndPlotIsWritten:TeamCommand.ATeamPlanFileRoundTrips:CertifiedPlanners.*:CertifiedPlannersTest.*:TeamSearchPlanners.*:TeamSearchPlannersTest.*:TeamCommand.EveryTeamPlanFile*:Issue15.NearlyHalfTurn*:AreaPerMetre.*"
    CACHE STRING "GoogleTest filter of the suite run under the sanitizers")
# With CLM_CGAL_CHECKS only geometry/region.cpp is built differently, so the
# checks build leaves out tests that drive the same region operations as
# others at many times the cost: the golden reports (byte compares of the
# release output) and the team route searches (about 400 s of CPU in all,
# measured 2026-12-16).
set(CLM_CHECKS_TEST_FILTER
    "-DataScenarios/GoldenReport.*:TeamSearchPlanners.*:TeamSearchPlannersTest.*"
    CACHE STRING "GoogleTest filter of the suite run with CGAL's checks on")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Sanitizers: every translation unit (and the clm program the CLI tests
# run) instrumented; any report aborts, so a test that meets one fails.
if(CLM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CLM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(CLM_SANITIZE ON)
  # Coverage feedback for libFuzzer in all code; the fuzz targets link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CLM_SANITIZE)
  # ccache (4.7) does not hash the ignorelist's contents, so after an edit of
  # it would return objects built with the old list: its digest goes into the
  # flags, and an edit reconfigures.
  set(CLM_SANITIZER_IGNORELIST ${CMAKE_CURRENT_SOURCE_DIR}/tests/sanitizer_ignorelist.txt)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CLM_SANITIZER_IGNORELIST})
  file(MD5 ${CLM_SANITIZER_IGNORELIST} CLM_SANITIZER_IGNORELIST_MD5)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -fsanitize-ignorelist=${CLM_SANITIZER_IGNORELIST}
                      -DCLM_SANITIZER_IGNORELIST_MD5=${CLM_SANITIZER_IGNORELIST_MD5})
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_program(CLM_CCACHE ccache)
if(CLM_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CLM_CCACHE})
endif()

find_package(CGAL REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
find_library(CLM_MPFI_LIBRARY mpfi REQUIRED)
find_library(CLM_MPFR_LIBRARY mpfr REQUIRED)
find_path(CLM_MPFI_INCLUDE mpfi.h REQUIRED)
# Geographic routes and missions (app/geo): Debian libgeographiclib-dev, libpugixml-dev.
find_library(CLM_GEOGRAPHICLIB_LIBRARY GeographicLib REQUIRED)
find_path(CLM_GEOGRAPHICLIB_INCLUDE GeographicLib/LocalCartesian.hpp REQUIRED)
find_package(pugixml REQUIRED)

# The static libraries also go into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_library(clm_warnings INTERFACE)
target_compile_options(clm_warnings INTERFACE -Wall -Wextra -Wpedantic)

# --- geometry: exact numbers, paths, exact regions -------------------------
add_library(clm_geometry
  geometry/rational.cpp
  geometry/interval.cpp
  geometry/rotation.cpp
  geometry/path.cpp
  geometry/region.cpp
  geometry/corridor.cpp
  geometry/random_path.cpp
  geometry/quadratic_root.cpp
  geometry/swath.cpp
  geometry/half_plane.cpp
  geometry/internal/unit_vector_grid.cpp
  geometry/polyline_deviation.cpp
  geometry/route_fit.cpp
)
# Installed headers keep their layout under include/clm ("geometry/path.h").
target_include_directories(clm_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/clm>
  ${CLM_MPFI_INCLUDE})
target_link_libraries(clm_geometry
  PUBLIC ${CLM_MPFI_LIBRARY} ${CLM_MPFR_LIBRARY} PkgConfig::GMP
  PRIVATE CGAL::CGAL $<BUILD_INTERFACE:clm_warnings>)
# region.cpp is the only translation unit that includes CGAL. clm runs no
# threads (parallel work goes to processes, parallel/worker_process.h), so CGAL's
# thread support goes: with it the lazy kernel pays a std::call_once, a futex
# syscall here, for every exact value (a third of the verifier's time).
set(CLM_REGION_DEFINITIONS CGAL_HAS_NO_THREADS)
if(NOT CLM_CGAL_CHECKS)
  # CGAL re-validates arrangements after each operation unless NDEBUG is set.
  list(APPEND CLM_REGION_DEFINITIONS NDEBUG CGAL_NDEBUG)
endif()
set_source_files_properties(geometry/region.cpp PROPERTIES COMPILE_DEFINITIONS "${CLM_REGION_DEFINITIONS}")
if(CLM_CGAL_CHECKS)
  # Release flags carry -DNDEBUG, which would switch CGAL's checks off again;
  # source options come after them on the command line.
  set_source_files_properties(geometry/region.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
endif()
# GMP's rationals allocate on nearly every operation; tcmalloc serves them
# faster than glibc's malloc (verifier about 20 % faster, README "Measured").
# Optional: the runtime library alone is enough (Debian libtcmalloc-minimal4).
# Linked into clm's own executables only: a library user's program, or
# Python, keeps its allocator.
# Not with the sanitizers, which bring their own allocator.
if(NOT CLM_SANITIZE)
  find_library(CLM_TCMALLOC NAMES tcmalloc_minimal libtcmalloc_minimal.so.4)
endif()
if(CLM_TCMALLOC)
  message(STATUS "clm: allocator ${CLM_TCMALLOC}")
endif()
function(clm_use_fast_allocator target)
  if(CLM_TCMALLOC)
    target_link_libraries(${target} PRIVATE ${CLM_TCMALLOC})
  endif()
endfunction()

# --- parallel: forked worker processes that answer lines of text; knows no
# geometry, so anything may link it (the verifier, the sweep command) ------
add_library(clm_parallel parallel/worker_process.cpp parallel/exact_double_text.cpp)
target_include_directories(clm_parallel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/clm>)
target_link_libraries(clm_parallel PRIVATE $<BUILD_INTERFACE:clm_warnings>)

# --- planner: CLM and its variants, timelines -------------------------------
add_library(clm_planner
  planner/plan.cpp
  planner/scenario.cpp
  planner/traversal_spacing.cpp
  planner/clm_planner.cpp
  planner/clm_certified_planner.cpp
  planner/timeline.cpp
  planner/team_plan.cpp
  planner/team_planner.cpp
  planner/plan_search.cpp
  planner/gap_spurs.cpp
  planner/team_search.cpp
  planner/lane_route_search.cpp
  planner/internal/float_geometry.cpp
  planner/internal/cover_model.cpp
  planner/internal/route.cpp
  planner/internal/route_search.cpp
  planner/internal/route_polish.cpp
  planner/internal/route_searches_in_workers.cpp
)
target_include_directories(clm_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(clm_planner PUBLIC clm_geometry PRIVATE clm_parallel $<BUILD_INTERFACE:clm_warnings>)

# --- proofs: lemma and theorem checks, verifiers ---------------------------
add_library(clm_proofs
  proofs/area_lemma.cpp
  proofs/plan_bounds.cpp
  proofs/min_separation.cpp
  proofs/worst_case.cpp
  proofs/plan_swaths.cpp
  proofs/spatial_verifier.cpp
  proofs/mapped_at_time.cpp
  proofs/internal/local_jet.cpp
  proofs/internal/timely_bounds.cpp
  proofs/internal/temporal_cell.cpp
  proofs/internal/cell_refinement.cpp
  proofs/internal/parallel_narrowing.cpp
  proofs/internal/earliest_failure.cpp
  proofs/temporal_verifier.cpp
  proofs/failure_timeline.cpp
  proofs/verify_report.cpp
  proofs/min_speed.cpp
  proofs/speed_bracket.cpp
  proofs/certified_planners.cpp
  proofs/speed_lower_bound.cpp
)
target_include_directories(clm_proofs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(clm_proofs PUBLIC clm_planner clm_parallel PRIVATE $<BUILD_INTERFACE:clm_warnings>)

# --- app/io: JSON and text I/O, kept out of the exact core ------------------
add_library(clm_io
  app/io/json_document.cpp
  app/io/number_text.cpp
  app/io/input_limits.cpp
  app/io/path_reader.cpp
  app/io/path_writer.cpp
  app/io/plan_io.cpp
  app/io/svg_writer.cpp
  app/io/sweep_plot.cpp
  app/io/timeline_plot.cpp
  app/io/render.cpp
  app/io/scenario_reader.cpp
  app/io/report_json.cpp
  app/io/status_text.cpp
)
target_include_directories(clm_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(clm_io PUBLIC clm_proofs nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:clm_warnings>)

# --- app/geo: WGS84 routes in, autopilot missions and GeoJSON out ----------
add_library(clm_geo
  app/geo/local_frame.cpp
  app/geo/route_reader.cpp
  app/geo/mission.cpp
  app/geo/mission_model.cpp
  app/geo/geojson_export.cpp
)
target_include_directories(clm_geo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CLM_GEOGRAPHICLIB_INCLUDE})
target_link_libraries(clm_geo PUBLIC clm_io PRIVATE ${CLM_GEOGRAPHICLIB_LIBRARY} pugixml::pugixml clm_warnings)

# --- app: the clm program (its commands a library, so fuzz targets call them)
add_library(clm_app STATIC
  app/command_line.cpp
  app/memory_limit.cpp
  app/command_lemma.cpp
  app/command_plan.cpp
  app/command_verify.cpp
  app/command_min_speed.cpp
  app/command_sweep.cpp
  app/command_render.cpp
  app/command_timeline.cpp
  app/command_min_uavs.cpp
  app/command_random_path.cpp
  app/command_import_route.cpp
  app/command_export.cpp
)
target_include_directories(clm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clm_app PUBLIC clm_geo clm_io clm_proofs Boost::program_options PRIVATE clm_warnings)
add_executable(clm app/main.cpp)
target_link_libraries(clm PRIVATE clm_app clm_warnings)
clm_use_fast_allocator(clm)

# --- the package: find_package(clm) gives clm::parallel, clm::geometry,
# clm::planner, clm::proofs, clm::io and clm::clm (all of them) -------------
add_library(clm_all INTERFACE)
target_link_libraries(clm_all INTERFACE clm_io)
foreach(layer parallel geometry planner proofs io)
  set_target_properties(clm_${layer} PROPERTIES EXPORT_NAME ${layer})
  add_library(clm::${layer} ALIAS clm_${layer})
endforeach()
set_target_properties(clm_all PROPERTIES EXPORT_NAME clm)
add_library(clm::clm ALIAS clm_all)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS clm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS clm_parallel clm_geometry clm_planner clm_proofs clm_io clm_all EXPORT clmTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY parallel geometry planner proofs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/clm
  FILES_MATCHING PATTERN "*.h" PATTERN internal EXCLUDE)
install(DIRECTORY app/io DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/clm/app FILES_MATCHING PATTERN "*.h")
install(EXPORT clmTargets NAMESPACE clm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clm)
configure_package_config_file(cmake/clmConfig.cmake.in ${CMAKE_BINARY_DIR}/clmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clm)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/clmConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/clmConfig.cmake ${CMAKE_BINARY_DIR}/clmConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/clm)

# --- python: `import clm` (python/clm/__init__.py over the _clm extension) ---
if(CLM_SANITIZE)
  # An instrumented extension needs the sanitizer runtime preloaded into the
  # interpreter; the release build tests the module.
  set(CLM_BUILD_PYTHON OFF)
endif()
if(CLM_BUILD_PYTHON)
  # Debian's interpreter, the one python3-dev, pybind11-dev and python3-pytest
  # belong to (pass -DPython_EXECUTABLE=... for another).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(CLM_BUILD_PYTHON AND pybind11_FOUND)
  pybind11_add_module(clm_python MODULE python/clm_module.cpp)
  set_target_properties(clm_python PROPERTIES OUTPUT_NAME _clm LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/clm)
  target_link_libraries(clm_python PRIVATE clm_io clm_warnings)
  configure_file(python/clm/__init__.py ${CMAKE_BINARY_DIR}/python/clm/__init__.py COPYONLY)
  # Where the interpreter looks under a prefix: lib/python3.11/dist-packages
  # for Debian's, lib/python3.11/site-packages for most others.
  if(NOT DEFINED CLM_PYTHON_INSTALL_DIR)
    execute_process(COMMAND ${Python_EXECUTABLE} -c
      "import sysconfig; p = sysconfig.get_path('platlib'); print(p[p.index('lib/python'):])"
      OUTPUT_VARIABLE CLM_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  install(TARGETS clm_python LIBRARY DESTINATION ${CLM_PYTHON_INSTALL_DIR}/clm)
  install(FILES python/clm/__init__.py DESTINATION ${CLM_PYTHON_INSTALL_DIR}/clm)
  message(STATUS "clm: Python module for ${Python_EXECUTABLE} (PYTHONPATH=${CMAKE_BINARY_DIR}/python; installs to <prefix>/${CLM_PYTHON_INSTALL_DIR})")
elseif(CLM_BUILD_PYTHON)
  message(STATUS "clm: pybind11 not found (Debian: pybind11-dev python3-dev): no Python module")
endif()

if(CLM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(CLM_TEST_SOURCES
    tests/test_data.cpp
    tests/support/first_cover_oracle.cpp
    tests/support/grid_estimate.cpp
    tests/geometry/rational_test.cpp
    tests/geometry/rotation_test.cpp
    tests/geometry/path_test.cpp
    tests/geometry/corridor_test.cpp
    tests/geometry/swath_test.cpp
    tests/geometry/region_test.cpp
    tests/geometry/random_path_test.cpp
    tests/geometry/quadratic_root_test.cpp
    tests/geometry/half_plane_test.cpp
    tests/planner/timeline_test.cpp
    tests/planner/clm_planner_test.cpp
    tests/planner/route_test.cpp
    tests/proofs/worst_case_test.cpp
    tests/proofs/spatial_verifier_test.cpp
    tests/proofs/temporal_verifier_test.cpp
    tests/proofs/temporal_dense_grid_test.cpp
    tests/proofs/failure_timeline_test.cpp
    tests/proofs/team_test.cpp
    tests/proofs/verify_report_test.cpp
    tests/proofs/min_speed_test.cpp
    tests/proofs/area_per_metre_test.cpp
    tests/proofs/certified_planners_test.cpp
    tests/proofs/team_planners_test.cpp
    tests/proofs/internal/local_jet_test.cpp
    tests/proofs/mapped_at_time_test.cpp
    tests/proofs/plan_swaths_test.cpp
    tests/parallel/worker_process_test.cpp
    tests/planner/route_polish_test.cpp
    tests/planner/gap_spurs_test.cpp
    tests/planner/route_searches_in_workers_test.cpp
    tests/app/io/json_document_test.cpp
    tests/app/io/scenario_reader_test.cpp
    tests/app/bad_input_test.cpp
    tests/app/plan_file_test.cpp
    tests/app/verify_command_test.cpp
    tests/app/golden_report_test.cpp
    tests/app/sweep_command_test.cpp
    tests/app/sweep_plot_test.cpp
    tests/app/render_command_test.cpp
    tests/app/timeline_command_test.cpp
    tests/app/team_command_test.cpp
    tests/route_sampling.cpp
    tests/geometry/route_fit_test.cpp
    tests/app/route_import_test.cpp
    tests/app/mission_export_test.cpp
    tests/app/hostile_input_test.cpp
    tests/app/command_help_test.cpp
    tests/properties/report_properties_test.cpp
  )
  if(CLM_SANITIZE)
    # Files whose every test CLM_SANITIZE_TEST_FILTER leaves out, and the
    # oracles only they use: not compiled there.
    list(REMOVE_ITEM CLM_TEST_SOURCES
      tests/properties/report_properties_test.cpp
      tests/app/sweep_plot_test.cpp
      tests/proofs/failure_timeline_test.cpp
      tests/proofs/temporal_dense_grid_test.cpp
      tests/proofs/team_planners_test.cpp
      tests/proofs/area_per_metre_test.cpp
      tests/app/golden_report_test.cpp
      tests/support/first_cover_oracle.cpp
      tests/support/grid_estimate.cpp)
  endif()
  add_executable(clm_tests ${CLM_TEST_SOURCES})
  target_compile_definitions(clm_tests PRIVATE
    CLM_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    CLM_EXECUTABLE="$<TARGET_FILE:clm>")
  target_include_directories(clm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(clm_tests PRIVATE clm_geo clm_io clm_proofs GTest::gtest_main clm_warnings)
  clm_use_fast_allocator(clm_tests)
  add_dependencies(clm_tests clm)
  if(CLM_SANITIZE)
    # The sanitizers make the suite several times slower: a subset there.
    target_compile_definitions(clm_tests PRIVATE CLM_SANITIZE=1)
    gtest_discover_tests(clm_tests DISCOVERY_TIMEOUT 300 TEST_FILTER "${CLM_SANITIZE_TEST_FILTER}")
  elseif(CLM_CGAL_CHECKS)
    gtest_discover_tests(clm_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${CLM_CHECKS_TEST_FILTER}")
  else()
    gtest_discover_tests(clm_tests DISCOVERY_TIMEOUT 60)
  endif()
  # After the discovered cases (include files run in the order added): the
  # slowest cases first under ctest -j.
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/tests/slow_tests.cmake)
  # The checks build (CLM_CGAL_CHECKS) builds only clm_tests: these need the
  # whole tree.
  if(TARGET clm_python AND NOT CLM_CGAL_CHECKS)
    add_test(NAME python_module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
    set_tests_properties(python_module PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CLM_EXECUTABLE=$<TARGET_FILE:clm>;CLM_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data" COST 37)
  endif()
  if(NOT CLM_CGAL_CHECKS AND NOT CLM_SANITIZE)
    # cmake --install into a fresh prefix, then examples/cpp built against it
    # with find_package(clm) and run.
    add_test(NAME installed_package COMMAND ${CMAKE_COMMAND} -DCLM_BUILD_DIR=${CMAKE_BINARY_DIR}
      -DCLM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DCLM_WORK_DIR=${CMAKE_BINARY_DIR}/installed_package_test
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/installed_package_test.cmake)
    # examples/slurm on a single-node Slurm started by the test; skipped
    # (exit 77) where slurmd cannot run.
    add_test(NAME slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/slurm/slurm_sweep_test.sh $<TARGET_FILE:clm>
      ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 24)
    set_tests_properties(installed_package PROPERTIES COST 24)
  endif()
endif()

# --- fuzz targets (libFuzzer): each runs for CLM_FUZZ_SECONDS as a test, and
# its seeds and the crashes it once found (tests/fuzz/regressions) replay as
# a second test.
if(CLM_FUZZ AND CLM_BUILD_TESTS)
  foreach(target number_text path_reader scenario_reader plan_reader verify_spatial)
    add_executable(fuzz_${target} tests/fuzz/fuzz_${target}.cpp)
    target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz)
    target_link_libraries(fuzz_${target} PRIVATE clm_app clm_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz)
    add_test(NAME fuzz_${target}_replay
             COMMAND fuzz_${target} -runs=0 ${fuzz_dir}/regressions/${target} ${fuzz_dir}/seeds/${target})
    add_test(NAME fuzz_${target}
             COMMAND ${fuzz_dir}/run_fuzz.sh $<TARGET_FILE:fuzz_${target}> ${CLM_FUZZ_SECONDS}
                     ${CMAKE_CURRENT_BINARY_DIR}/fuzz/${target} ${fuzz_dir}/seeds/${target}
                     ${fuzz_dir}/regressions/${target} ${fuzz_dir}/json.dict)
    set_tests_properties(fuzz_${target} PROPERTIES TIMEOUT 600)
  endforeach()
endif()

if(CLM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_corridor benchmarks/bench_corridor.cpp)
  target_link_libraries(bench_corridor PRIVATE clm_geometry benchmark::benchmark clm_warnings)
  clm_use_fast_allocator(bench_corridor)
  add_executable(bench_planner benchmarks/bench_planner.cpp)
  target_link_libraries(bench_planner PRIVATE clm_planner benchmark::benchmark clm_warnings)
  clm_use_fast_allocator(bench_planner)
  # Scenario benchmarks read data/ and link the I/O library.
  foreach(bench bench_spatial bench_temporal bench_render bench_certified_planners bench_team)
    add_executable(${bench} benchmarks/${bench}.cpp)
    target_compile_definitions(${bench} PRIVATE CLM_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    target_link_libraries(${bench} PRIVATE clm_io benchmark::benchmark clm_warnings)
    clm_use_fast_allocator(${bench})
  endforeach()
  # The approaches users have today, for the scenario table only (issue 7).
  add_library(clm_baselines STATIC
    benchmarks/baselines/float_scene.cpp
    benchmarks/baselines/raster_baseline.cpp
    benchmarks/baselines/polygon_baseline.cpp
  )
  target_include_directories(clm_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks)
  target_link_libraries(clm_baselines PUBLIC clm_planner PRIVATE $<BUILD_INTERFACE:clm_warnings>)
  # Boost.Geometry's own headers trip GCC 12's flow analysis.
  set_source_files_properties(benchmarks/baselines/polygon_baseline.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
  add_executable(bench_scenarios benchmarks/scenario_table.cpp)
  target_compile_definitions(bench_scenarios PRIVATE CLM_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(bench_scenarios PRIVATE clm_baselines clm_io clm_warnings)
  clm_use_fast_allocator(bench_scenarios)
endif()

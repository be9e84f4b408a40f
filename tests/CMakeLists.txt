find_package(GTest REQUIRED)
include(GoogleTest)

# rbcx_test(name LABEL files...): one executable per test file group, its tests labelled so
# `ctest -L fast` / `-L validation` / `-L threads` (the threaded ones, also run under TSan) select them;
# `-L long` are the on-demand cases that CI leaves out.
function(rbcx_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${RBCX_TEST_LIBS})
  rbcx_target_defaults(${name})
  # One OpenMP thread per test process: ctest runs tests in parallel, and spinning OpenMP
  # barriers of two processes on two cores slow each other down badly. Tests that need more
  # threads ask for them explicitly.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1
                       DISCOVERY_TIMEOUT 60)
endfunction()

set(RBCX_TEST_LIBS rbcx_lattice)
rbcx_test(test_lattice_fast fast
  lattice/test_params.cpp
  lattice/test_conservation.cpp
  lattice/test_couette.cpp
  lattice/test_sweep_reference.cpp)
# The sweep's AVX2 build too (sweep_dispatch.cpp picks AVX-512 where the CPU has it): the same
# comparisons with the kernel forced.
gtest_discover_tests(test_lattice_fast TEST_PREFIX avx2. TEST_FILTER "LatticeSweep.*"
                     PROPERTIES LABELS fast ENVIRONMENT "OMP_NUM_THREADS=1;RBCX_ISA=avx2" DISCOVERY_TIMEOUT 60)
rbcx_test(test_lattice_validation validation
  lattice/test_poiseuille.cpp
  lattice/test_shear_wave.cpp
  lattice/test_precision.cpp)

set(RBCX_TEST_LIBS rbcx_membrane)
rbcx_test(test_membrane_fast fast
  membrane/test_mesh.cpp
  membrane/test_elastic.cpp
  membrane/test_bending.cpp
  membrane/test_bending_modes.cpp
  membrane/test_penalties.cpp)

# The Stokes boundary-integral capsule: the lattice-free reference of the capsule validations.
add_library(rbcx_test_stokes STATIC sim/stokes_capsule.cpp)
target_link_libraries(rbcx_test_stokes PUBLIC rbcx_membrane)
rbcx_target_defaults(rbcx_test_stokes)

set(RBCX_TEST_LIBS rbcx_sim rbcx_test_stokes)
rbcx_test(test_coupling_fast fast
  sim/test_stokes_capsule.cpp
  coupling/test_ib.cpp
  sim/test_units_diagnostics.cpp
  sim/test_regime.cpp
  sim/test_orientation.cpp)
rbcx_test(test_sim_validation validation
  sim/test_capsule.cpp
  sim/test_capsule_neohookean.cpp
  sim/test_capsule_bending.cpp
  sim/test_stokes_capsule_linear.cpp)
# Capsules at R = 8, 12, 16: on demand (`ctest -L long`).
rbcx_test(test_capsule_convergence long
  sim/test_capsule_convergence.cpp)

set(RBCX_TEST_LIBS rbcx_study rbcx_view rbcx_sim)
rbcx_test(test_study_fast fast
  study/test_study.cpp)

# The cost model against measured runs: fit and check runs interleaved in one process (the
# machine's drift hits both alike), alone on the machine (RUN_SERIAL), one thread. On demand
# (`long`): it compares times, which is a benchmark's job, and one check run (level 4 in a 4 R
# box) sits at -20% to -35% of its prediction, so in CI it failed 2 runs in 5 (README).
add_executable(test_cost_model study/test_cost_model.cpp)
target_link_libraries(test_cost_model PRIVATE GTest::gtest_main rbcx_scene rbcx_study)
rbcx_target_defaults(test_cost_model)
gtest_discover_tests(test_cost_model PROPERTIES LABELS long RUN_SERIAL TRUE ENVIRONMENT OMP_NUM_THREADS=1
                     DISCOVERY_TIMEOUT 60)

set(RBCX_TEST_LIBS rbcx_scene)
rbcx_test(test_rbc_validation validation
  sim/test_rbc_validation.cpp
  sim/test_jeffery.cpp)
set(RBCX_TEST_LIBS rbcx_scene rbcx_io)
rbcx_test(test_stability stability
  sim/test_stability.cpp)
# Long cases, on demand only (`ctest -L long`; scripts/test leaves them out).
rbcx_test(test_stability_long long
  sim/test_stability_long.cpp)
set(RBCX_TEST_LIBS rbcx_io rbcx_membrane)
rbcx_test(test_swinging_long long
  sim/test_swinging_long.cpp)
target_compile_definitions(test_swinging_long PRIVATE RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(RBCX_TEST_LIBS rbcx_io rbcx_scene)
rbcx_test(test_shipped_regimes_long long
  sim/test_shipped_regimes_long.cpp)
target_compile_definitions(test_shipped_regimes_long PRIVATE RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(t test_stability test_stability_long test_swinging_long test_shipped_regimes_long)
  target_compile_definitions(${t} PRIVATE RBCX_BINARY="$<TARGET_FILE:rbcx>")
  add_dependencies(${t} rbcx)
endforeach()
set(RBCX_TEST_LIBS rbcx_scene)
rbcx_test(test_scene_fast fast
  scene/test_scene.cpp
  sim/test_pipeline.cpp
  sim/test_overlap.cpp
  sim/test_single_precision.cpp)
target_compile_definitions(test_scene_fast PRIVATE RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(RBCX_TEST_LIBS rbcx_io)
rbcx_test(test_io_fast fast
  io/test_results.cpp)

set(RBCX_TEST_LIBS rbcx_view rbcx_membrane)
rbcx_test(test_view_fast fast
  view/test_streamlines.cpp
  view/test_views.cpp)

set(RBCX_TEST_LIBS rbcx_render rbcx_membrane)
rbcx_test(test_render_fast fast
  render/test_render.cpp)

# The run loop and the solver thread link no GL (rbcx_run alone).
set(RBCX_TEST_LIBS rbcx_run)
rbcx_test(test_run_fast fast
  run/test_runner.cpp
  run/test_session_loan.cpp)
rbcx_test(test_run_threads threads
  run/test_channel.cpp
  run/test_session.cpp
  lattice/test_plane_queue.cpp)

set(RBCX_TEST_LIBS rbcx_ui)
rbcx_test(test_ui_fast fast
  ui/test_recording.cpp
  ui/test_recording_writer.cpp
  ui/test_kept_panel.cpp)
target_compile_definitions(test_ui_fast PRIVATE RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(RBCX_TEST_LIBS rbcx_sweepplan)
rbcx_test(test_sweep_fast fast
  sweep/test_plan.cpp)

set(RBCX_TEST_LIBS rbcx_serveproto)
rbcx_test(test_serve_fast fast
  serve/test_protocol.cpp)
# The civetweb server with real sockets: a stalled viewer beside a live one (civetweb's own
# client API plays the live one).
set(RBCX_TEST_LIBS rbcx_serve ${CIVETWEB_LIBRARY})
rbcx_test(test_serve_threads threads
  serve/test_server.cpp)
target_include_directories(test_serve_threads PRIVATE ${CIVETWEB_INCLUDE_DIR})

# `rbcx serve` in Debian's headless chromium, driven by Playwright (tests/browser; label
# browser): where node and the npm package are there (scripts/test installs them).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE AND EXISTS ${PROJECT_SOURCE_DIR}/tests/browser/node_modules/playwright-core)
  add_test(NAME test_serve_browser
           COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/browser/serve_test.mjs $<TARGET_FILE:rbcx>
                   ${PROJECT_SOURCE_DIR}/assets/scenes/validation_G0.2.toml ${PROJECT_BINARY_DIR}/browser)
  set_tests_properties(test_serve_browser PROPERTIES LABELS browser TIMEOUT 600 RUN_SERIAL TRUE)
endif()

set(RBCX_TEST_LIBS rbcx_io)
rbcx_test(test_cli_fast fast
  app/test_cli.cpp
  app/test_cli_render.cpp
  app/test_cli_play.cpp
  app/test_cli_resume.cpp
  app/test_cli_study.cpp
  app/test_cli_sweep.cpp)
target_compile_definitions(test_cli_fast PRIVATE RBCX_BINARY="$<TARGET_FILE:rbcx>" RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_fast rbcx)
# Every shipped recording played at its quick preset ends classified (label long: ~40 min).
rbcx_test(test_recordings_long long
  app/test_recordings_classified_long.cpp)
target_compile_definitions(test_recordings_long PRIVATE RBCX_BINARY="$<TARGET_FILE:rbcx>" RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_recordings_long rbcx)
# The MPI sweep runner, where MPI is (label `mpi`: not under the sanitizers, whose runtime
# and OpenMPI's do not mix).
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  rbcx_test(test_cli_sweep_mpi mpi
    app/test_cli_sweep_mpi.cpp)
  target_compile_definitions(test_cli_sweep_mpi PRIVATE RBCX_BINARY="$<TARGET_FILE:rbcx>"
                             RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RBCX_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(test_cli_sweep_mpi rbcx)
endif()
rbcx_test(test_paraview validation
  io/test_paraview.cpp)
target_compile_definitions(test_paraview PRIVATE RBCX_BINARY="$<TARGET_FILE:rbcx>" RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_paraview rbcx)

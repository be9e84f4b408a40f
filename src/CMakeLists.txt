# Targets by concern; links point one way: app -> bench/... -> lattice. The solver libraries
# link no GL, UI or file code.
# The sweep kernel is built twice, for AVX2 and AVX-512, and picked at run time.
foreach(isa avx2 avx512)
  add_library(rbcx_sweep_${isa} OBJECT lattice/sweep_kernel.cpp)
  target_include_directories(rbcx_sweep_${isa} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rbcx_sweep_${isa} PRIVATE OpenMP::OpenMP_CXX)
  target_compile_definitions(rbcx_sweep_${isa} PRIVATE RBCX_SWEEP_NS=sweep_${isa})
  rbcx_target_defaults(rbcx_sweep_${isa})
endforeach()
target_compile_options(rbcx_sweep_avx2 PRIVATE -march=x86-64-v3)
target_compile_options(rbcx_sweep_avx512 PRIVATE -march=x86-64-v4 -mprefer-vector-width=512
                       --param=vect-partial-vector-usage=2)
# GCC does not schedule instructions before register allocation on x86 unless asked. The
# collision is core-bound (one thread: the same MLUPS with the lattice in L3 as in DRAM), and
# with the pressure-aware scheduler, and the register allocator weighing the loop's pressure,
# its ~350 instructions per vector run 10-25% faster (AVX-512, one thread, 128 x 64 x 64,
# forced, best of 5, two rounds: float 311, 309 -> 370, 334 MLUPS, double 162, 160 -> 202,
# 200; the scheduler alone 366, 336 and 188, 173; AVX2 +1-6%). Scheduling and allocation
# reorder, they do not reassociate: the results are the same bits (scripts/same-results).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  foreach(isa avx2 avx512)
    target_compile_options(rbcx_sweep_${isa} PRIVATE -fschedule-insns -fsched-pressure -fira-loop-pressure)
  endforeach()
endif()

add_library(rbcx_lattice STATIC
  lattice/params.cpp
  lattice/lattice.cpp
  lattice/sweep_dispatch.cpp
  $<TARGET_OBJECTS:rbcx_sweep_avx2>
  $<TARGET_OBJECTS:rbcx_sweep_avx512>)
target_include_directories(rbcx_lattice PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_lattice PUBLIC OpenMP::OpenMP_CXX)
rbcx_target_defaults(rbcx_lattice)

# Membrane mechanics: meshes, shapes, elastic laws, bending, penalties. Eigen only.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_library(rbcx_membrane STATIC
  membrane/mesh.cpp
  membrane/gather.cpp
  membrane/shapes.cpp
  membrane/elastic.cpp
  membrane/bending.cpp
  membrane/dihedral.cpp
  membrane/helfrich.cpp
  membrane/penalties.cpp
  membrane/lanes.cpp
  membrane/triangle_terms.cpp
  membrane/membrane.cpp)
target_include_directories(rbcx_membrane PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_membrane PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
rbcx_target_defaults(rbcx_membrane)

# Immersed-boundary coupling between membrane nodes and the lattice.
add_library(rbcx_coupling STATIC
  coupling/delta.cpp
  coupling/ib.cpp)
target_include_directories(rbcx_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_coupling PUBLIC rbcx_lattice rbcx_membrane)
rbcx_target_defaults(rbcx_coupling)

# The coupled simulation: units, time loop, diagnostics. No files, no rendering.
add_library(rbcx_sim STATIC
  sim/units.cpp
  sim/diagnostics.cpp
  sim/regime.cpp
  sim/orientation.cpp
  sim/slice.cpp
  sim/watchdog.cpp
  sim/model.cpp
  sim/state.cpp
  sim/step.cpp
  sim/measure.cpp
  sim/simulation.cpp)
target_include_directories(rbcx_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_sim PUBLIC rbcx_coupling)
rbcx_target_defaults(rbcx_sim)

# Scene files (TOML) -> validated, immutable scenes -> solver setups.
find_package(tomlplusplus REQUIRED)
add_library(rbcx_scene STATIC
  scene/scene.cpp
  scene/toml_text.cpp
  scene/validity.cpp)
target_include_directories(rbcx_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_scene PUBLIC rbcx_sim PRIVATE tomlplusplus::tomlplusplus)
rbcx_target_defaults(rbcx_scene)

# Results files: HDF5 (C API) and the XDMF index ParaView opens.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(rbcx_io STATIC
  io/results.cpp
  io/results_reader.cpp
  io/checkpoint.cpp
  io/table.cpp)
target_include_directories(rbcx_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rbcx_io PUBLIC rbcx_membrane ${HDF5_C_LIBRARIES})
target_compile_definitions(rbcx_io PUBLIC ${HDF5_C_DEFINITIONS})
rbcx_target_defaults(rbcx_io)

# Studies: the cost model's fit, Pareto fronts, published values to compare with. Eigen only.
add_library(rbcx_study STATIC
  study/cost_fit.cpp
  study/pareto.cpp
  study/published.cpp)
target_include_directories(rbcx_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_study PUBLIC Eigen3::Eigen)
rbcx_target_defaults(rbcx_study)

# The view layer: snapshots to draw lists (frames), no GL. Eigen only.
add_library(rbcx_view STATIC
  view/camera.cpp
  view/colour.cpp
  view/section.cpp
  view/streamlines.cpp
  view/views.cpp
  view/chart.cpp
  view/regime_map.cpp)
target_include_directories(rbcx_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_view PUBLIC Eigen3::Eigen)
rbcx_target_defaults(rbcx_view)

# The GL layer: OSMesa context, embedded shaders, ImGui draw lists, PNG and movie output.
include(EmbedShaders)
rbcx_embed_shaders(${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
add_library(rbcx_render STATIC
  render/context_osmesa.cpp
  render/gl_program.cpp
  render/renderer.cpp
  render/png.cpp
  render/jpeg.cpp
  render/movie.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
target_include_directories(rbcx_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${IMGUI_INCLUDE_DIR})
target_link_libraries(rbcx_render PUBLIC rbcx_view PkgConfig::OSMESA ${IMGUI_LIBRARY} ${STB_LIBRARY} Threads::Threads
                      PRIVATE PkgConfig::TURBOJPEG)
rbcx_target_defaults(rbcx_render)

# Running a scene: the one run loop (cadence of outputs, watchdog, regime, observers) and the
# solver-thread session with its command queue and frame hand-over. No GL, no files.
add_library(rbcx_run STATIC
  run/runner.cpp
  run/session.cpp
  run/snapshot_of.cpp)
target_include_directories(rbcx_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_run PUBLIC rbcx_scene rbcx_view Threads::Threads)
rbcx_target_defaults(rbcx_run)

# Exploration and playback: the ImGui panel drawn into frames, recordings. Knows no files beyond
# the recording and scene it parses.
add_library(rbcx_ui STATIC
  ui/recording.cpp
  ui/recording_writer.cpp
  ui/results_panel.cpp
  ui/panel_window.cpp
  ui/kept_panel.cpp
  ui/panel.cpp)
target_include_directories(rbcx_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_ui PUBLIC rbcx_run rbcx_render Threads::Threads PRIVATE tomlplusplus::tomlplusplus)
rbcx_target_defaults(rbcx_ui)

# Measurements shared by `rbcx bench` and the Google Benchmark targets.
add_library(rbcx_perf STATIC
  bench/stream.cpp
  bench/lattice_bench.cpp
  bench/step_bench.cpp
  bench/render_bench.cpp)
target_include_directories(rbcx_perf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_perf PUBLIC rbcx_lattice rbcx_sim rbcx_render)
rbcx_target_defaults(rbcx_perf)

# A sweep's plan (axes, points, the order and wall time on R ranks) and its file format.
add_library(rbcx_sweepplan STATIC
  sweep/plan.cpp
  sweep/sweep_file.cpp)
target_include_directories(rbcx_sweepplan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbcx_sweepplan PRIVATE rbcx_scene tomlplusplus::tomlplusplus)
rbcx_target_defaults(rbcx_sweepplan)

# `rbcx serve`: the browser's messages (pure, fuzzed), the status JSON, and the civetweb server
# (Debian's libcivetweb-dev, WebSocket built in). ImGui input lives here too, beside the panel.
add_library(rbcx_serveproto STATIC
  serve/protocol.cpp
  serve/status.cpp)
target_include_directories(rbcx_serveproto PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
rbcx_target_defaults(rbcx_serveproto)
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)
include(EmbedPage)
rbcx_embed_page(${PROJECT_SOURCE_DIR}/assets/serve.html ${CMAKE_CURRENT_BINARY_DIR}/serve_page.cpp)
add_library(rbcx_serve STATIC
  serve/server.cpp
  serve/imgui_input.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/serve_page.cpp)
target_include_directories(rbcx_serve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CIVETWEB_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR})
target_link_libraries(rbcx_serve PUBLIC rbcx_serveproto Threads::Threads PRIVATE ${CIVETWEB_LIBRARY})
rbcx_target_defaults(rbcx_serve)

add_executable(rbcx
  app/main.cpp
  app/cmd_bench.cpp
  app/bench_args.cpp
  app/cmd_bench_lattice.cpp
  app/cmd_bench_step.cpp
  app/cmd_bench_render.cpp
  app/cmd_bench_play.cpp
  app/cmd_bench_serve.cpp
  app/cmd_check.cpp
  app/cmd_run.cpp
  app/cmd_render.cpp
  app/results_view.cpp
  app/run_output.cpp
  app/folder_lock.cpp
  app/cmd_play.cpp
  app/cmd_study.cpp
  app/study_rows.cpp
  app/child_process.cpp
  app/cost_model_file.cpp
  app/cmd_sweep.cpp
  app/sweep_run.cpp
  app/sweep_figures.cpp
  app/cmd_serve.cpp
  app/serve_shared.cpp
  app/serve_results.cpp)
target_compile_definitions(rbcx PRIVATE RBCX_VERSION="${PROJECT_VERSION}" RBCX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rbcx PRIVATE rbcx_perf rbcx_scene rbcx_io rbcx_render rbcx_ui rbcx_study rbcx_sweepplan rbcx_serve
                      tomlplusplus::tomlplusplus)
# The MPI runner of `rbcx sweep`, when MPI is there (scripts/deps installs OpenMPI).
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_sources(rbcx PRIVATE app/sweep_mpi.cpp)
  target_link_libraries(rbcx PRIVATE MPI::MPI_C)
  # The C API only (OpenMPI's deprecated C++ bindings would need libmpi_cxx).
  target_compile_definitions(rbcx PRIVATE RBCX_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
rbcx_target_defaults(rbcx)

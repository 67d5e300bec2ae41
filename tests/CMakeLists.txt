find_package(GTest REQUIRED)
include(GoogleTest)

set(SEICHE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared folder beside the repository")

function(seiche_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE seiche_core seiche_warnings GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SEICHE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEICHE_SHARED_DIR="${SEICHE_SHARED_DIR}")
  # One thread per test process: ctest runs tests side by side, and a test that wants threads
  # (tests/physics/threads_test.cpp) asks for them itself.
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" ENVIRONMENT "OMP_NUM_THREADS=1" DISCOVERY_TIMEOUT 60)
endfunction()

seiche_test(unit_tests unit
  unit/kernels_test.cpp
  unit/operators_test.cpp
  unit/viscosity_laminar_test.cpp
  unit/cell_list_test.cpp
  unit/pair_split_test.cpp
  unit/eos_test.cpp
  unit/geometry_test.cpp
  unit/case_parse_test.cpp
  unit/case_keys_test.cpp
  unit/wave_theory_test.cpp
  unit/wave_maker_test.cpp
  unit/prescribed_motion_test.cpp
  unit/open_boundary_test.cpp
  unit/mesh_test.cpp
  unit/heightmap_test.cpp
  unit/floating_body_test.cpp
  unit/body_contact_test.cpp
  unit/checkpoint_test.cpp
  unit/particle_estimate_test.cpp
  unit/integrator_rates_test.cpp
  unit/momentum_test.cpp
  unit/validation_test.cpp
  unit/riemann_test.cpp
  unit/riemann_momentum_test.cpp
  unit/ppe_test.cpp
  unit/shifting_test.cpp
  unit/free_surface_test.cpp
  unit/probes_test.cpp
  unit/surface_probe_test.cpp
  unit/formulation_parse_test.cpp
  unit/wall_adami_test.cpp
  unit/wall_repulsive_test.cpp
  unit/wall_guard_test.cpp
  unit/materials_test.cpp
  unit/turbulence_test.cpp
  unit/exact_sum_test.cpp)
target_link_libraries(unit_tests PRIVATE seiche_validation)

seiche_test(physics_tests physics
  physics/device_engine_test.cpp
  physics/hydrostatic_test.cpp
  physics/dam_break_test.cpp
  physics/restart_test.cpp
  physics/threads_test.cpp
  physics/moving_wall_test.cpp
  physics/formulations_test.cpp
  physics/compensated_sums_test.cpp
  physics/repulsive_wall_test.cpp
  physics/riemann_still_water_test.cpp
  physics/pair_counts_test.cpp
  physics/symmetric_pairs_test.cpp
  physics/halo_hook_test.cpp
  physics/block_loads_test.cpp
  physics/open_boundary_test.cpp
  physics/turbulent_channel_test.cpp
  physics/air_water_test.cpp
  physics/flush_sensor_test.cpp)

# The physics tests that run for minutes (wave flumes, floating bodies, two layers), labelled
# `physics_long` (one word: gtest_discover_tests splits a list of labels and loses all but the
# first): the release suite runs them; the double and sanitize test presets leave them out
# (their exclude filter, `^validation|long`) (the sanitizers' skip themselves; their code is
# under those builds in the unit and restart tests).
seiche_test(physics_long_tests physics_long
  physics/wave_flume_test.cpp
  physics/two_layer_test.cpp
  physics/floating_body_test.cpp)

target_link_libraries(physics_tests PRIVATE seiche_validation)

# Its own executable: it takes the place of malloc for the whole process (to count allocations).
seiche_test(allocation_tests physics physics/isph_allocation_test.cpp)

# The CUDA device engine against the CPU engine (label `gpu`, DEVELOPERS.md): skipped, with
# the reason, where no CUDA device is present. Built whatever the build: without CUDA it says so.
seiche_test(gpu_tests gpu gpu/device_gpu_test.cpp)

add_subdirectory(cli)
add_subdirectory(validation)

# Tests of the `seiche` command as a user runs it, and of its output read by users' tools.
find_program(SEICHE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(SEICHE_BIN $<TARGET_FILE:seiche>)
set(CLI_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Each exits 0 and prints what is expected (expect_output.py checks both).
add_test(NAME cli.version COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/expect_output.py "^seiche [0-9]+\\.[0-9]+\\.[0-9]+" ${SEICHE_BIN} --version)
set_tests_properties(cli.version PROPERTIES LABELS cli)

foreach(case hydrostatic_2d dam_break_2d dam_break_3d surge_front_2d)
  add_test(NAME cli.check.${case} COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/expect_output.py
    "particles +[0-9]+ \\([0-9]+ fluid, [0-9]+ wall.*initial dt.*cost +about [0-9]+ steps.*memory.*resolved settings"
    ${SEICHE_BIN} check --verbose ${PROJECT_SOURCE_DIR}/cases/${case}.toml)
  set_tests_properties(cli.check.${case} PROPERTIES LABELS cli)
endforeach()

# What check reports of the 3-D dam break's geometry: the walls' share of the particles and of a
# step's time, the water column's faces and volume as written (its 0.67 m side is no whole number
# of spacings), the post's height, where the sensor attached to the post landed.
add_test(NAME cli.check.geometry_report COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/expect_output.py
  "wall: [0-9]+ % of the particles and about [0-9]+ % of the time of a step.*block +geometry\\[1\\] \\(fluid box\\).*faces x 0 \\.\\. 0\\.4, y 0 \\.\\. 0\\.67, z 0 \\.\\. 0\\.3; fills 0\\.0804 m\\^3 \\(\\+0\\.00 %.*block +geometry\\[2\\] \\(wall box\\).*z 0 \\.\\. 0\\.45;.*probes\\.pressure\\[0\\]\\.surface_normal += \\[-1, 0, 0\\]"
  ${SEICHE_BIN} check --verbose ${PROJECT_SOURCE_DIR}/cases/dam_break_3d.toml)
set_tests_properties(cli.check.geometry_report PROPERTIES LABELS cli)

add_test(NAME cli.bad_input COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/bad_input_test.py ${SEICHE_BIN})
add_test(NAME cli.vtu_meshio COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/vtu_meshio_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR})
add_test(NAME cli.docs_current COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/docs_current_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR})
add_test(NAME cli.interrupt_and_restart COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/interrupt_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR})
add_test(NAME cli.unstable_run COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/unstable_run_test.py ${SEICHE_BIN})
add_test(NAME cli.bench_json COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/bench_json_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR})
add_test(NAME cli.check_formulations COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/check_formulations_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR})
add_test(NAME cli.initial_fields COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/initial_fields_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR})
add_test(NAME cli.validate_formulation COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/validate_formulation_test.py ${SEICHE_BIN})
add_test(NAME cli.validate_level_budget COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/validate_level_budget_test.py ${SEICHE_BIN})
add_test(NAME cli.hostile_input COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/hostile_input_test.py ${SEICHE_BIN})
add_test(NAME cli.reflection COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/reflection_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.reflection PROPERTIES LABELS cli)
add_test(NAME cli.restart_exact COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/restart_exact_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bad_input cli.vtu_meshio cli.docs_current cli.interrupt_and_restart cli.unstable_run cli.bench_json
  cli.initial_fields cli.check_formulations cli.validate_formulation cli.validate_level_budget cli.hostile_input cli.restart_exact PROPERTIES
  LABELS cli ENVIRONMENT "OMP_NUM_THREADS=1")

# Runs over MPI ranks (mpirun --oversubscribe): the same bytes on 1, 2 and 3 ranks as in one
# process, a stop on 3 ranks continued on 2, kill -9 of a rank, the refusals.
if(SEICHE_WITH_MPI)
  add_test(NAME cli.mpi_ranks COMMAND ${SEICHE_PYTHON} ${CLI_DIR}/mpi_test.py ${SEICHE_BIN} ${PROJECT_SOURCE_DIR} ${SEICHE_MPIEXEC})
  set_tests_properties(cli.mpi_ranks PROPERTIES LABELS cli TIMEOUT 900)
endif()

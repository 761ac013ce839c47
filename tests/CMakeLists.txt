# Each tests/<label>/*.cpp is one GoogleTest executable; its folder is its ctest label
# (unit, integration, regression, stability).
find_package(GTest REQUIRED)
include(GoogleTest)

# The smallest library target each test needs (a test that only runs the slamsph binary needs
# none): the build, not a convention, then keeps a test of a lower layer off the upper ones.
# A new test is added here.
set(test_checkpoint_resume_links slamsph_io)
set(test_cli_errors_links "")
set(test_determinism_links slamsph_io)
set(test_hydrostatic_tank_links slamsph_fluid)
set(test_refinement_basin_links slamsph_fluid)
set(test_hull_output_links "")
set(test_study_links slamsph_io)
set(test_submerged_body_links slamsph_run)
set(test_thread_policy_links "")
set(test_thread_share_links slamsph_run)
set(test_user_mistakes_links slamsph_io)
set(test_wall_push_out_links slamsph_io)
set(test_dambreak_front_links slamsph_scene)
set(test_deadrise_range_links slamsph_run)
set(test_wedge_drops_links slamsph_run)
set(test_wedge_similarity_links slamsph_run)
set(test_zhao_imposed_links slamsph_run)
set(test_hard_cases_links slamsph_io slamsph_case)
set(test_unstable_runs_links slamsph_io)
set(test_case_bodies_links slamsph_case)
set(test_case_loader_links slamsph_case)
set(test_case_schema_links slamsph_case)
set(test_cost_estimate_links slamsph_run)
set(test_echo_advice_links slamsph_run)
set(test_coupled_free_fall_links slamsph_coupling)
set(test_csv_writer_links slamsph_io)
set(test_body_dynamics_links slamsph_coupling)
set(test_field_writer_links slamsph_io)
set(test_ghost_completeness_links slamsph_fluid)
set(test_graded_layout_links slamsph_fluid)
set(test_hull_ghosts_links slamsph_fluid)
set(test_hull_polygon_links slamsph_bodies)
set(test_imposed_motion_links slamsph_coupling)
set(test_kernel_links slamsph_fluid)
set(test_level_buffers_links slamsph_fluid)
set(test_mass_properties_links slamsph_bodies)
set(test_momentum_conservation_links slamsph_fluid)
set(test_neighbour_list_links slamsph_fluid)
set(test_particle_refinement_links slamsph_fluid)
set(test_particle_shifting_links slamsph_fluid)
set(test_pair_rates_links slamsph_fluid)
set(test_pressure_sensor_links slamsph_fluid)
set(test_progress_links slamsph_run)
set(test_resolution_advisor_links slamsph_run)
set(test_rk3_order_links slamsph_fluid)
set(test_symplectic_step_links slamsph_fluid)
set(test_run_report_links slamsph_io)
set(test_time_step_links slamsph_fluid)

foreach(label unit integration regression stability)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    if(NOT DEFINED ${name}_links)
      message(FATAL_ERROR "tests/CMakeLists.txt: say which targets ${name} links (${name}_links)")
    endif()
    target_link_libraries(${name} PRIVATE ${${name}_links} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
      SLAMSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      SLAMSPH_BIN="$<TARGET_FILE:slamsph>"
      SLAMSPH_TEST_TMP="${CMAKE_BINARY_DIR}/test_tmp")
    add_dependencies(${name} slamsph)
    # ctest -j runs tests side by side on the cores: each in-process run takes one thread unless it
    # asks for more (--threads), and idle OpenMP threads sleep instead of spinning, which would
    # otherwise slow a neighbouring test several-fold on a 2-core machine.
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT
                         "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE" DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()

# libFuzzer over the case loader (tests/fuzz/, docs/fuzzing.md): builds its own clang project in
# <build>/fuzz, then fuzzes for 60 s; fails on any crash, hang or sanitizer report.
find_program(SLAMSPH_CLANGXX clang++)
if(SLAMSPH_CLANGXX)
  add_test(NAME fuzz_case_loader COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz-case-loader 60)
  set_tests_properties(fuzz_case_loader PROPERTIES LABELS integration TIMEOUT 600 ENVIRONMENT
                       "FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz;FUZZ_CXX=${SLAMSPH_CLANGXX}")
else()
  message(WARNING "clang++ not found: the fuzz_case_loader test is left out (scripts/install-deps)")
endif()

# The validation report's arithmetic (order of convergence, Pareto front, knee) on constructed
# study tables (tools/test_validation_report.py); needs python3 with numpy and matplotlib.
add_test(NAME validation_report COMMAND /usr/bin/python3
         ${CMAKE_SOURCE_DIR}/tools/test_validation_report.py)
set_tests_properties(validation_report PROPERTIES LABELS unit TIMEOUT 300)

# The momentum-theory force of tools/wagner.py (the reference of tools/zhao_compare.py's point
# check) against the similarity law, a finite difference and the RK4 drop model.
add_test(NAME wagner_tools COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/test_wagner.py)
set_tests_properties(wagner_tools PROPERTIES LABELS unit TIMEOUT 120)

# The accuracy map's fit and Wagner scales (tools/test_accuracy_map.py) on constructed data.
add_test(NAME accuracy_map_tool COMMAND /usr/bin/python3
         ${CMAKE_SOURCE_DIR}/tools/test_accuracy_map.py)
set_tests_properties(accuracy_map_tool PROPERTIES LABELS unit TIMEOUT 120)

# The wall-transmission share of tools/wall_transmission.py on constructed lattices
# (tools/test_wall_transmission.py): 1 for a first row Δx/2 from the wall.
add_test(NAME wall_transmission_tool COMMAND /usr/bin/python3
         ${CMAKE_SOURCE_DIR}/tools/test_wall_transmission.py)
set_tests_properties(wall_transmission_tool PROPERTIES LABELS unit TIMEOUT 120)

# The averaged pressure peaks of tools/peak_series.py on constructed self-similar profiles
# (tools/test_peak_series.py).
add_test(NAME peak_series_tool COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/test_peak_series.py)
set_tests_properties(peak_series_tool PROPERTIES LABELS unit TIMEOUT 120)
# The window statistics of tools/plot_bodies.py on a constructed force history with one
# transient sample (tools/test_plot_bodies.py).
add_test(NAME plot_bodies_tool COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/test_plot_bodies.py)
set_tests_properties(plot_bodies_tool PROPERTIES LABELS unit TIMEOUT 120)

# The run-against-run figures of tools/compare_runs.py (pointwise and mean) on constructed
# histories sampled at different times (tools/test_compare_runs.py).
add_test(NAME compare_runs_tool COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/test_compare_runs.py)
set_tests_properties(compare_runs_tool PROPERTIES LABELS unit TIMEOUT 120)

# The (26) pressure term against the consistent form on constructed lattices
# (tools/test_front_error.py): 0.31·P/(ρh) on the first fine row of a factor-2 front.
add_test(NAME front_error_tool COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/test_front_error.py)
set_tests_properties(front_error_tool PROPERTIES LABELS unit TIMEOUT 120)

# The sources are clang-formatted, and clang-tidy finds nothing in the library sources
# (.clang-tidy); both need the packaged clang tools (scripts/install-deps).
add_test(NAME format_check COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-format)
set_tests_properties(format_check PROPERTIES LABELS unit TIMEOUT 120)
find_program(SLAMSPH_RUN_CLANG_TIDY run-clang-tidy-14)
if(SLAMSPH_RUN_CLANG_TIDY)
  add_test(NAME clang_tidy COMMAND ${CMAKE_SOURCE_DIR}/scripts/tidy ${CMAKE_BINARY_DIR})
  set_tests_properties(clang_tidy PROPERTIES LABELS unit TIMEOUT 1200 ENVIRONMENT "TIDY_JOBS=2")
else()
  message(WARNING "run-clang-tidy-14 not found: the clang_tidy test is left out (scripts/install-deps)")
endif()

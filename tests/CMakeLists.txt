# Each tests/<label>/*.cpp is one GoogleTest executable; its folder is its ctest label
# (unit, integration, regression, stability).
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(label unit integration regression stability)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE slamsph_app GTest::gtest GTest::gtest_main)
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

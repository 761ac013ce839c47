cmake_minimum_required(VERSION 3.20)
project(slamsph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SLAMSPH_NATIVE "Tune the fluid for the build machine (-march=native; +40% pair rate)" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
# DART hosts the rigid bodies by default; without it (SLAMSPH_WITH_DART=OFF, or not installed)
# the build has the library-free Newton-Euler backend only (coupling/BodyDynamics.hpp).
option(SLAMSPH_WITH_DART "Build the DART rigid-body backend" ON)
if(SLAMSPH_WITH_DART)
  find_package(DART 6.12 REQUIRED COMPONENTS dart CONFIG)
endif()

add_compile_options(-Wall -Wextra -Wno-unknown-pragmas)
# CI builds with warnings as errors (.ci/run); a user's build does not stop on a new compiler's
# new warning.
option(SLAMSPH_WERROR "Treat compiler warnings as errors" OFF)
if(SLAMSPH_WERROR)
  add_compile_options(-Werror)
endif()
# compile_commands.json: what scripts/tidy reads.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# bodies: hull shapes and mass properties (pure geometry, no dynamics library).
file(GLOB SLAMSPH_BODIES_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bodies/*.cpp)
add_library(slamsph_bodies STATIC ${SLAMSPH_BODIES_SRC})
target_include_directories(slamsph_bodies PUBLIC ${CMAKE_SOURCE_DIR})

# fluid: knows no rigid-body dynamics library; uses the hull geometry of bodies/.
file(GLOB SLAMSPH_FLUID_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fluid/*.cpp)
add_library(slamsph_fluid STATIC ${SLAMSPH_FLUID_SRC})
target_include_directories(slamsph_fluid PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slamsph_fluid PUBLIC slamsph_bodies OpenMP::OpenMP_CXX)
# sqrt need not set errno (never read): without this a vectorised loop cannot use vsqrtpd.
target_compile_options(slamsph_fluid PRIVATE -fno-math-errno)
# Only the fluid's hot loops are tuned: code that shares Eigen types with the packaged DART
# must keep DART's instruction set (Eigen's alignment is part of the ABI).
if(SLAMSPH_NATIVE)
  target_compile_options(slamsph_fluid PRIVATE -march=native)
endif()

# coupling: body interface, its backends (DART in one translation unit), coupled RK3.
add_library(slamsph_coupling STATIC
            coupling/BodyDynamics.cpp coupling/CoupledSystem.cpp coupling/ImposedMotion.cpp
            coupling/NewtonEulerBodyDynamics.cpp coupling/RigidBodyStepper.cpp)
target_include_directories(slamsph_coupling PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slamsph_coupling PUBLIC slamsph_fluid slamsph_bodies)
if(SLAMSPH_WITH_DART)
  target_sources(slamsph_coupling PRIVATE coupling/DartBodyDynamics.cpp)
  target_link_libraries(slamsph_coupling PRIVATE dart)
  set_source_files_properties(coupling/BodyDynamics.cpp PROPERTIES COMPILE_DEFINITIONS
                              SLAMSPH_HAVE_DART)
endif()

# apps/: case, scene, io, run, study, and the CLI (apps/CMakeLists.txt).
add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)

find_package(benchmark QUIET)
if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/tools/bench)
  add_subdirectory(tools/bench)
endif()

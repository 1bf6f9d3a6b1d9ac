cmake_minimum_required(VERSION 3.20)
project(gaitforge VERSION 0.1.0 LANGUAGES CXX)

# Simbody 3.7's headers do not compile as C++20 with g++ 12 (see doc/performance.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Simbody: prefer the Release build that scripts/build-simbody.sh caches outside the checkout
# (Debian's package was built without NDEBUG and runs its debug checks on every step); Debian's
# package is the fallback that always works. -DGAITFORGE_SIMBODY=debian forces the package.
set(GAITFORGE_SIMBODY "auto" CACHE STRING "Simbody to build against: auto, release or debian")
set_property(CACHE GAITFORGE_SIMBODY PROPERTY STRINGS auto release debian)
if(DEFINED ENV{GAITFORGE_CACHE})
  set(gaitforge_cache "$ENV{GAITFORGE_CACHE}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(gaitforge_cache "$ENV{XDG_CACHE_HOME}/gaitforge")
else()
  set(gaitforge_cache "$ENV{HOME}/.cache/gaitforge")
endif()
set(GAITFORGE_SIMBODY_PREFIX "${gaitforge_cache}/simbody-3.7-release" CACHE PATH
  "Where scripts/build-simbody.sh installs the Release Simbody")
set(gaitforge_release_simbody_found OFF)
# find_package reuses a cached Simbody_DIR: drop it when it points at the other Simbody, so
# switching between the two needs no fresh build folder.
string(FIND "${Simbody_DIR}" "${GAITFORGE_SIMBODY_PREFIX}" gaitforge_simbody_dir_in_prefix)
if(NOT GAITFORGE_SIMBODY STREQUAL "debian" AND EXISTS "${GAITFORGE_SIMBODY_PREFIX}/.complete")
  if(NOT gaitforge_simbody_dir_in_prefix EQUAL 0)
    unset(Simbody_DIR CACHE)
  endif()
  find_package(Simbody 3.7 CONFIG PATHS "${GAITFORGE_SIMBODY_PREFIX}" NO_DEFAULT_PATH)
  set(gaitforge_release_simbody_found ${Simbody_FOUND})
endif()
if(gaitforge_release_simbody_found)
  set(GAITFORGE_SIMBODY_BUILD "Release build in ${GAITFORGE_SIMBODY_PREFIX}")
elseif(GAITFORGE_SIMBODY STREQUAL "release")
  message(FATAL_ERROR "GAITFORGE_SIMBODY=release but no finished build in "
    "${GAITFORGE_SIMBODY_PREFIX}: run scripts/build-simbody.sh")
else()
  if(gaitforge_simbody_dir_in_prefix EQUAL 0 OR NOT Simbody_FOUND)
    unset(Simbody_DIR CACHE)
  endif()
  find_package(Simbody REQUIRED)
  set(GAITFORGE_SIMBODY_BUILD "Debian package (built without NDEBUG)")
endif()
message(STATUS "gaitforge: Simbody ${Simbody_VERSION}, ${GAITFORGE_SIMBODY_BUILD}")
find_package(Eigen3 REQUIRED)
# Debian ships NLopt's C and C++ configurations in cmake/nlopt and cmake/nlopt_cxx, both
# named NLopt: prefer the C++ one (NLopt::nlopt_cxx, the library with GN_AGS).
find_package(NLopt REQUIRED CONFIG
  HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
find_package(SUNDIALS REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
# URDF robots (model/urdf_robot.h): urdfdom and the TinyXML it reads with, through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml console_bridge)
# MPI is optional (doc/distributed.md): with it, `mpirun -np N gaitforge run|compare` spreads
# the work over N processes; without it the program builds and behaves the same on one.
# -DGAITFORGE_MPI=OFF builds without it even where it is installed.
option(GAITFORGE_MPI "Build with MPI when it is found" ON)
set(GAITFORGE_MPI_BUILD "without MPI")
if(GAITFORGE_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(GAITFORGE_MPI_BUILD "with MPI ${MPI_CXX_VERSION}")
  endif()
endif()
message(STATUS "gaitforge: ${GAITFORGE_MPI_BUILD}")

add_subdirectory(lib)
add_subdirectory(apps)
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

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

find_package(Simbody REQUIRED)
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

add_subdirectory(lib)
add_subdirectory(apps)
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

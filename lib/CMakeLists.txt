# gaitforge_base: everything that needs no Simbody (core, joint functions, optimizers,
# study-file parsing). Keeping it Simbody-free lets optimizers be tested on analytic
# functions in milliseconds.
file(GLOB_RECURSE base_sources CONFIGURE_DEPENDS
  gaitforge/core/*.cpp gaitforge/functions/*.cpp gaitforge/opt/*.cpp gaitforge/study/*.cpp
  gaitforge/report/*.cpp)
add_library(gaitforge_base STATIC ${base_sources})
target_include_directories(gaitforge_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(gaitforge_base PRIVATE -Wall -Wextra)
target_link_libraries(gaitforge_base PUBLIC Threads::Threads fmt::fmt
  NLopt::nlopt_cxx
  PRIVATE tomlplusplus::tomlplusplus Eigen3::Eigen)

# gaitforge_sim: models, simulation, costs, the phase runner: everything on Simbody.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS
  gaitforge/model/*.cpp gaitforge/sim/*.cpp gaitforge/phase/*.cpp gaitforge/cost/*.cpp gaitforge/run/*.cpp
  gaitforge/simopt/*.cpp)
add_library(gaitforge_sim STATIC ${sim_sources})
target_include_directories(gaitforge_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Simbody headers are system headers: their std::iterator deprecation warnings are not ours.
target_include_directories(gaitforge_sim SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_compile_options(gaitforge_sim PRIVATE -Wall -Wextra)
target_link_libraries(gaitforge_sim PUBLIC gaitforge_base ${Simbody_LIBRARIES}
  nlohmann_json::nlohmann_json)

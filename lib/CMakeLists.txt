# gaitforge_base: everything that needs no Simbody (core, joint functions, optimizers,
# study-file parsing). Keeping it Simbody-free lets optimizers be tested on analytic
# functions in milliseconds.
file(GLOB_RECURSE base_sources CONFIGURE_DEPENDS
  gaitforge/core/*.cpp gaitforge/functions/*.cpp gaitforge/opt/*.cpp gaitforge/settings/*.cpp
  gaitforge/study/*.cpp gaitforge/report/*.cpp)
add_library(gaitforge_base STATIC ${base_sources})
target_include_directories(gaitforge_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The results page's own script, style and markup (report/page/), compiled in as raw strings so
# that `gaitforge report` needs no file beside the program (report/results_page.h).
set(page_dir ${CMAKE_CURRENT_SOURCE_DIR}/gaitforge/report/page)
file(READ ${page_dir}/results_page.js RESULTS_PAGE_JS)
file(READ ${page_dir}/results_page.css RESULTS_PAGE_CSS)
file(READ ${page_dir}/results_page_body.html RESULTS_PAGE_BODY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page_dir}/results_page.js
  ${page_dir}/results_page.css ${page_dir}/results_page_body.html)
configure_file(${page_dir}/results_page_assets.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/gaitforge/report/results_page_assets.h @ONLY)
target_include_directories(gaitforge_base PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(gaitforge_base PRIVATE -Wall -Wextra)
# nlohmann_json is public: best.json's reader (report/best_run.h) speaks JSON in its header.
target_link_libraries(gaitforge_base PUBLIC Threads::Threads fmt::fmt
  NLopt::nlopt_cxx nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus Eigen3::Eigen)

# gaitforge_sim: models, simulation, costs, the phase runner: everything on Simbody.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS
  gaitforge/model/*.cpp gaitforge/sim/*.cpp gaitforge/phase/*.cpp gaitforge/cost/*.cpp gaitforge/run/*.cpp
  gaitforge/simopt/*.cpp gaitforge/control/*.cpp gaitforge/distributed/*.cpp)
list(REMOVE_ITEM sim_sources ${CMAKE_CURRENT_SOURCE_DIR}/gaitforge/sim/sundials_simulation.cpp)

# The SUNDIALS integrators (CVODE, ARKODE), sealed off from Simbody's own SUNDIALS. libSimTKmath carries the
# SUNDIALS 2 copy inside CPodes and exports its N_Vector functions (N_VNew_Serial, ...) under
# the same names as SUNDIALS 6.4's, with another struct layout: linked normally, one of the
# two binds to the other's and fails (seen here: SUNLinSol_Dense refused the vectors). So
# sundials_simulation.cpp and Debian's static SUNDIALS 6 archives are linked into one relocatable
# object whose symbols are all made local except gaitforge's own: inside it every SUNDIALS
# call binds to SUNDIALS 6, and Simbody keeps its copy. Its COMDAT groups (inline functions,
# vtables) are dissolved too, or the final link would drop them as duplicates of other
# objects' while the now-local references still point into them.
add_library(gaitforge_sundials_objects OBJECT gaitforge/sim/sundials_simulation.cpp)
target_include_directories(gaitforge_sundials_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gaitforge_sundials_objects SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(gaitforge_sundials_objects PRIVATE -Wall -Wextra)
target_link_libraries(gaitforge_sundials_objects PRIVATE SUNDIALS::cvode_static SUNDIALS::arkode_static)
set(sundials_bundle ${CMAKE_CURRENT_BINARY_DIR}/gaitforge_sundials_bundle.o)
set(sundials_archives)
foreach(lib cvode arkode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint generic)
  list(APPEND sundials_archives $<TARGET_FILE:SUNDIALS::${lib}_static>)
endforeach()
add_custom_command(OUTPUT ${sundials_bundle}
  COMMAND ${CMAKE_LINKER} -r -o ${sundials_bundle}.partial $<TARGET_OBJECTS:gaitforge_sundials_objects>
          --start-group ${sundials_archives} --end-group
  COMMAND ${CMAKE_OBJCOPY} --wildcard --keep-global-symbol=_ZN9gaitforge*
          --remove-section=.group ${sundials_bundle}.partial ${sundials_bundle}
  DEPENDS gaitforge_sundials_objects $<TARGET_OBJECTS:gaitforge_sundials_objects>
  COMMAND_EXPAND_LISTS VERBATIM
  COMMENT "Sealing CVODE and ARKODE (SUNDIALS 6) into one object")
set_source_files_properties(${sundials_bundle} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)

add_library(gaitforge_sim STATIC ${sim_sources} ${sundials_bundle})
target_include_directories(gaitforge_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Simbody headers are system headers: their std::iterator deprecation warnings are not ours.
target_include_directories(gaitforge_sim SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_compile_options(gaitforge_sim PRIVATE -Wall -Wextra)
target_link_libraries(gaitforge_sim PUBLIC gaitforge_base ${Simbody_LIBRARIES}
  nlohmann_json::nlohmann_json PRIVATE PkgConfig::URDFDOM Eigen3::Eigen)

# The cluster transport (distributed/cluster.cpp) speaks MPI only when the build found it.
if(MPI_CXX_FOUND)
  target_link_libraries(gaitforge_sim PUBLIC MPI::MPI_CXX)
  target_compile_definitions(gaitforge_sim PRIVATE GAITFORGE_WITH_MPI=1)
endif()

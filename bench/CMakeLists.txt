file(GLOB bench_sources CONFIGURE_DEPENDS *.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE gaitforge_sim)
endforeach()
# bench_model_costs finds the stored regression runs of the checkout it was built from.
target_compile_definitions(bench_model_costs PRIVATE "GAITFORGE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

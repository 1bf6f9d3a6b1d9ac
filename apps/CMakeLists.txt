add_executable(gaitforge gaitforge/main.cpp)
target_link_libraries(gaitforge PRIVATE gaitforge_sim CLI11::CLI11)
target_compile_definitions(gaitforge PRIVATE GAITFORGE_VERSION="${PROJECT_VERSION}"
  GAITFORGE_SIMBODY_BUILD="Simbody ${Simbody_VERSION}, ${GAITFORGE_SIMBODY_BUILD}"
  GAITFORGE_MPI_BUILD="${GAITFORGE_MPI_BUILD}")

# Debian's Simbody (built without NDEBUG) spawns the visualizer under its debug name and looks
# beside the program first: a link to the visualizer Debian ships is enough (engine notes).
if(NOT gaitforge_release_simbody_found)
  set(gaitforge_visualizer "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/simbody/libexec/simbody-visualizer")
  add_custom_command(TARGET gaitforge POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink ${gaitforge_visualizer}
            $<TARGET_FILE_DIR:gaitforge>/simbody-visualizer_d
    VERBATIM)
endif()

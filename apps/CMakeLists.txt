add_executable(gaitforge gaitforge/main.cpp)
target_link_libraries(gaitforge PRIVATE gaitforge_sim CLI11::CLI11)
target_compile_definitions(gaitforge PRIVATE GAITFORGE_VERSION="${PROJECT_VERSION}"
  GAITFORGE_SIMBODY_BUILD="Simbody ${Simbody_VERSION}, ${GAITFORGE_SIMBODY_BUILD}")

# Tests mirror lib/: tests/opt/ga_test.cpp tests lib/gaitforge/opt/ga.cpp.
# Base tests link only the Simbody-free library; the rest link gaitforge_sim.
include(GoogleTest)
file(GLOB_RECURSE base_tests CONFIGURE_DEPENDS
  core/*_test.cpp functions/*_test.cpp opt/*_test.cpp settings/*_test.cpp study/*_test.cpp
  report/*_test.cpp)
file(GLOB_RECURSE sim_tests CONFIGURE_DEPENDS
  model/*_test.cpp sim/*_test.cpp phase/*_test.cpp cost/*_test.cpp run/*_test.cpp
  simopt/*_test.cpp control/*_test.cpp)

# The plot tests decode the PNGs they check.
find_package(PNG REQUIRED)
add_executable(base_tests ${base_tests})
target_link_libraries(base_tests PRIVATE gaitforge_base GTest::gtest_main PNG::PNG)
target_compile_definitions(base_tests PRIVATE "GAITFORGE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
gtest_discover_tests(base_tests DISCOVERY_TIMEOUT 60)

if(sim_tests)
  add_executable(sim_tests ${sim_tests})
  target_link_libraries(sim_tests PRIVATE gaitforge_sim GTest::gtest_main)
  # The regression test reads the stored best results under tests/data/.
  target_compile_definitions(sim_tests PRIVATE "GAITFORGE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
endif()

# End-to-end: the command line (the gaitforge binary) on the two-link study at the quick budget.
file(GLOB app_test_sources CONFIGURE_DEPENDS app/*_test.cpp)
if(app_test_sources)
  add_executable(app_tests ${app_test_sources})
  target_link_libraries(app_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(app_tests PRIVATE
    "GAITFORGE_BIN=\"$<TARGET_FILE:gaitforge>\""
    "GAITFORGE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  add_dependencies(app_tests gaitforge)
  # The quick run takes a minute or two; on a busy machine more.
  gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()

add_executable(gaitforge gaitforge/main.cpp)
target_link_libraries(gaitforge PRIVATE gaitforge_sim CLI11::CLI11)

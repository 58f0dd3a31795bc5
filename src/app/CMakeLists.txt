# The ninatune executable: the only place that wires the layers together (DESIGN.md section 1).
add_executable(ninatune main.cc simulate_command.cc output_directory.cc)
target_link_libraries(ninatune PRIVATE ninatune::io CLI11::CLI11 fmt::fmt ninatune_warnings)
target_compile_definitions(ninatune PRIVATE NINATUNE_VERSION="${PROJECT_VERSION}")

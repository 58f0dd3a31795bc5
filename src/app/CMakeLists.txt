# The ninatune executable: the only place that wires the layers together (DESIGN.md section 1).
# Every src/app/*.cc is part of it; a subcommand registers itself (commands.h).
file(GLOB NINATUNE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(ninatune ${NINATUNE_APP_SOURCES})
target_link_libraries(ninatune PRIVATE
  ninatune::io ninatune::identification ninatune::tuners CLI11::CLI11 fmt::fmt ninatune_warnings)
target_compile_definitions(ninatune PRIVATE NINATUNE_VERSION="${PROJECT_VERSION}"
                           NINATUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

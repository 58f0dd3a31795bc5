# ninatune::tuners — gain vector, Theorem-2 bound, robust objective over scenario sets, NLopt
# driver, parallel evaluation, checkpoints, export (DESIGN.md sections 7-8). Depends on src/
# only; reads the plant file that identification writes.
file(GLOB NINATUNE_TUNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
ninatune_layer(tuners
  SOURCES ${NINATUNE_TUNER_SOURCES}
  DEPS ninatune::io)
if(NINATUNE_TUNER_SOURCES)
  target_link_libraries(ninatune_tuners PRIVATE ${NINATUNE_NLOPT_TARGET} OpenMP::OpenMP_CXX)
endif()

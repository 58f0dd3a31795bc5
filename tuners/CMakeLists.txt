# ninatune::tuners — gain vector, Theorem-2 bound, robust objective over scenario sets, NLopt
# driver, parallel evaluation, checkpoints, export (DESIGN.md sections 7-8). Depends on src/
# only; reads the plant file that identification writes.
file(GLOB NINATUNE_TUNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER NINATUNE_TUNER_SOURCES EXCLUDE REGEX "/mpi_evaluator\\.cc$")
if(NINATUNE_MPI)
  list(APPEND NINATUNE_TUNER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi_evaluator.cc)
endif()
ninatune_layer(tuners
  SOURCES ${NINATUNE_TUNER_SOURCES}
  DEPS ninatune::io)
if(NINATUNE_TUNER_SOURCES)
  target_link_libraries(ninatune_tuners PRIVATE ${NINATUNE_NLOPT_TARGET} OpenMP::OpenMP_CXX)
endif()
if(NINATUNE_MPI)
  target_link_libraries(ninatune_tuners PUBLIC MPI::MPI_CXX)
  target_compile_definitions(ninatune_tuners PUBLIC NINATUNE_HAVE_MPI=1)
endif()

# ninatune::identification — log checks and preprocessing, equation-error least squares,
# Ceres output-error fit, covariance, validation (DESIGN.md section 6). Depends on src/ only;
# hands its result to the tuner through the plant file.
file(GLOB NINATUNE_IDENTIFICATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
ninatune_layer(identification
  SOURCES ${NINATUNE_IDENTIFICATION_SOURCES}
  DEPS ninatune::io)
if(NINATUNE_IDENTIFICATION_SOURCES)
  target_link_libraries(ninatune_identification PRIVATE Ceres::ceres)
endif()

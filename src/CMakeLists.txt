# The core layers. Third-party headers stay in their room: SUNDIALS only in
# simulation/cvode_integrator.cc, yaml-cpp/nlohmann-json only in io/, CLI11 only in app/.
ninatune_layer(core
  SOURCES core/input_error.cc core/time_grid.cc core/hash.cc core/memory_policy.cc
  DEPS Eigen3::Eigen fmt::fmt)

ninatune_layer(models SOURCES models/plant.cc DEPS ninatune::core)

ninatune_layer(controllers
  SOURCES controllers/reference.cc controllers/controller_config.cc
  DEPS ninatune::models)

ninatune_layer(simulation
  SOURCES simulation/cvode_integrator.cc simulation/rk4_integrator.cc simulation/dormand_prince_integrator.cc
          simulation/embedded_runge_kutta.cc simulation/rk43_integrator.cc
          simulation/closed_loop.cc simulation/simulator.cc simulation/open_loop_plant.cc
  DEPS ninatune::controllers)
target_link_libraries(ninatune_simulation PRIVATE SUNDIALS::cvode)
# The adapter's compiled CVODE kernels repeat the library's operations in its order, for the
# same bits, and Dormand-Prince's unrolled stage sums keep the loop's order, RK4(3)'s the
# operations of the fixed-step RK4: no a * x + y may become a fused multiply-add on a target
# that has one. The sampled loop hands the trace record's plant derivative (closed_loop.cc)
# to the embedded Runge-Kutta pairs as the first stage that
# simulator.cc would evaluate: both copies of the model must compile to the same operations.
# closed_loop.cc's one-joint LoadSideNonlinearity is Eigen's product to the bit only without
# contraction (with it, 31,010 of 200,000 random cases differed on an FMA target).
set_source_files_properties(simulation/cvode_integrator.cc simulation/dormand_prince_integrator.cc
                            simulation/embedded_runge_kutta.cc simulation/rk43_integrator.cc
                            simulation/rk4_integrator.cc
                            simulation/closed_loop.cc simulation/simulator.cc
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

ninatune_layer(metrics
  SOURCES metrics/tracking_metrics.cc metrics/step_metrics.cc
  DEPS ninatune::simulation)

ninatune_layer(io
  SOURCES io/yaml_reader.cc io/plant_file.cc io/gains_file.cc io/scenario_file.cc
          io/trace_csv.cc io/metrics_json.cc io/atomic_file.cc io/directory_lock.cc io/reference_csv.cc io/text_file.cc io/compare_file.cc
          io/gains_request.cc io/json_value.cc io/yaml_writer.cc
  DEPS ninatune::metrics)
target_link_libraries(ninatune_io PRIVATE ${NINATUNE_YAML_TARGET} nlohmann_json::nlohmann_json)

# src/app (the executable) is added by the top-level CMakeLists.txt after identification/ and
# tuners/, because it is the one target that wires all of them together.

// Benchmark of the exported C step (ninatune export --format c-controller): the shipped rig
// gains (build/tests/c_controller/rig, symbols rig_*), one call per iteration on a swinging,
// lagging link, through rig_step (positions only: the refusal checks and the state copies
// included) and rig_step_with_velocity. Run: build/tests/ninatune_bench
// --benchmark_filter=CController. For instruction counts, which the other engineers' load
// does not disturb: valgrind --tool=callgrind on the same filter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "rig/ninatune_controller.h"

namespace {

constexpr int kSignals = 4096;  // one precomputed period of the test signals, then repeat

struct Signals {
  std::vector<double> q_load, q_motor, ref, ref_dot, ref_ddot, q_load_dot, q_motor_dot;
};

const Signals& Swing() {
  static const Signals s = [] {
    Signals out;
    for (int k = 0; k < kSignals; ++k) {
      const double t = k * RIG_SAMPLE_TIME;
      out.ref.push_back(0.5 * std::sin(2.0 * t));
      out.ref_dot.push_back(std::cos(2.0 * t));
      out.ref_ddot.push_back(-2.0 * std::sin(2.0 * t));
      out.q_load.push_back(0.9 * out.ref.back());
      out.q_motor.push_back(50.0 * (out.q_load.back() + 0.001 * std::sin(40.0 * t)));
      out.q_load_dot.push_back(0.9 * out.ref_dot.back());
      out.q_motor_dot.push_back(50.0 * (out.q_load_dot.back() + 0.04 * std::cos(40.0 * t)));
    }
    return out;
  }();
  return s;
}

void BM_CControllerStep(benchmark::State& state) {
  const Signals& s = Swing();
  std::vector<double> buffer(RIG_STATE_DOUBLES);
  rig_reset(buffer.data());
  double tau = 0.0;
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rig_step(buffer.data(), &s.q_load[k], &s.q_motor[k], &s.ref[k],
                                      &s.ref_dot[k], &s.ref_ddot[k], &tau));
    benchmark::DoNotOptimize(tau);
    k = (k + 1) % kSignals;
  }
}
BENCHMARK(BM_CControllerStep);

void BM_CControllerStepWithVelocity(benchmark::State& state) {
  const Signals& s = Swing();
  std::vector<double> buffer(RIG_STATE_DOUBLES);
  rig_reset(buffer.data());
  double tau = 0.0;
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rig_step_with_velocity(
        buffer.data(), &s.q_load[k], &s.q_motor[k], &s.q_load_dot[k], &s.q_motor_dot[k],
        &s.ref[k], &s.ref_dot[k], &s.ref_ddot[k], &tau));
    benchmark::DoNotOptimize(tau);
    k = (k + 1) % kSignals;
  }
}
BENCHMARK(BM_CControllerStepWithVelocity);

}  // namespace

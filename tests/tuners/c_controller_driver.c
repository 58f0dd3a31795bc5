/* Drives an exported C controller (ninatune export --format c-controller, default names)
 * for the compile test (c_controller_compile_test.sh), built with -fsanitize=address,undefined:
 * the state buffer is malloc'ed at exactly nina_state_size() bytes, so a read or write past
 * the state is an ASan error. Checks: the state size matches NINA_STATE_DOUBLES, every
 * torque is finite, and a reset gives the same torques again (all state is in the buffer).
 * Then what a deployed loop meets: a state buffer at an odd address (a char array; UBSan
 * flags a misaligned double access), and steps refused for a NaN or infinite measurement or a
 * result that overflows (flagged, the last torques held, the state untouched, the next
 * difference taken over the whole gap). Exit 0 when clean. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ninatune_controller.h"

enum { kSteps = 5000 };

static int Run(void *state, double *torques) {
  double q_load[NINA_NUM_JOINTS], q_motor[NINA_NUM_JOINTS], ref[NINA_NUM_JOINTS];
  double ref_dot[NINA_NUM_JOINTS], ref_ddot[NINA_NUM_JOINTS], tau[NINA_NUM_JOINTS];
  int k, j;
  nina_reset(state);
  for (k = 0; k < kSteps; ++k) {
    const double t = k * NINA_SAMPLE_TIME;
    for (j = 0; j < NINA_NUM_JOINTS; ++j) {
      ref[j] = 0.5 * sin(2.0 * t + j);
      ref_dot[j] = cos(2.0 * t + j);
      ref_ddot[j] = -2.0 * sin(2.0 * t + j);
      q_load[j] = 0.9 * ref[j];             /* a lagging link */
      q_motor[j] = 50.0 * (q_load[j] + 0.001 * sin(40.0 * t));
    }
    if (nina_step(state, q_load, q_motor, ref, ref_dot, ref_ddot, tau) != NINA_STEP_OK) {
      fprintf(stderr, "step %d refused\n", k);
      return 1;
    }
    for (j = 0; j < NINA_NUM_JOINTS; ++j) {
      if (!(tau[j] == tau[j]) || tau[j] > 1e300 || tau[j] < -1e300) {
        fprintf(stderr, "non-finite torque at step %d, joint %d\n", k, j);
        return 1;
      }
      torques[k * NINA_NUM_JOINTS + j] = tau[j];
    }
  }
  return 0;
}

/* The signals of sample k of the run above, for the checks below. */
static void Sample(int k, double *q_load, double *q_motor, double *ref, double *ref_dot,
                   double *ref_ddot) {
  const double t = k * NINA_SAMPLE_TIME;
  int j;
  for (j = 0; j < NINA_NUM_JOINTS; ++j) {
    ref[j] = 0.5 * sin(2.0 * t + j);
    ref_dot[j] = cos(2.0 * t + j);
    ref_ddot[j] = -2.0 * sin(2.0 * t + j);
    q_load[j] = 0.9 * ref[j];
    q_motor[j] = 50.0 * (q_load[j] + 0.001 * sin(40.0 * t));
  }
}

static int Fail(const char *what) {
  fprintf(stderr, "%s\n", what);
  return 1;
}

/* After 100 accepted samples, sample 100 is lost (`spoil` makes it non-finite or overflowing,
 * expecting `code`): the step must return the code and hold the last torques, and the next
 * accepted step (sample 101) must equal one handed the velocities (q - q_prev) / (2 T), i.e.
 * the refused step left the state alone and the difference spans the whole gap. */
typedef void (*Spoil)(double *q_load, double *q_motor, double *ref, double *ref_dot);
static void NanLoad(double *q_load, double *q_motor, double *ref, double *ref_dot) {
  (void)q_motor, (void)ref, (void)ref_dot;
  q_load[NINA_NUM_JOINTS - 1] = NAN;
}
static void InfMotor(double *q_load, double *q_motor, double *ref, double *ref_dot) {
  (void)q_load, (void)ref, (void)ref_dot;
  q_motor[NINA_NUM_JOINTS - 1] = INFINITY;
}
static void NanRef(double *q_load, double *q_motor, double *ref, double *ref_dot) {
  (void)q_load, (void)q_motor, (void)ref_dot;
  ref[0] = NAN;
}
static void MinusInfRefDot(double *q_load, double *q_motor, double *ref, double *ref_dot) {
  (void)q_load, (void)q_motor, (void)ref;
  ref_dot[NINA_NUM_JOINTS - 1] = -INFINITY;
}
static void HugeLoad(double *q_load, double *q_motor, double *ref, double *ref_dot) {
  (void)q_motor, (void)ref, (void)ref_dot;
  q_load[0] = 1e308; /* finite, but Lambda e overflows */
}

static int CheckLostSample(Spoil spoil, int code) {
  double a[NINA_STATE_DOUBLES], b[NINA_STATE_DOUBLES];
  double q_load[NINA_NUM_JOINTS], q_motor[NINA_NUM_JOINTS], ref[NINA_NUM_JOINTS];
  double ref_dot[NINA_NUM_JOINTS], ref_ddot[NINA_NUM_JOINTS], tau[NINA_NUM_JOINTS];
  double held[NINA_NUM_JOINTS], tau_b[NINA_NUM_JOINTS], prev_load[NINA_NUM_JOINTS];
  double prev_motor[NINA_NUM_JOINTS], v_load[NINA_NUM_JOINTS], v_motor[NINA_NUM_JOINTS];
  int k, j;
  nina_reset(a);
  nina_reset(b);
  for (k = 0; k < 100; ++k) {
    Sample(k, q_load, q_motor, ref, ref_dot, ref_ddot);
    nina_step(a, q_load, q_motor, ref, ref_dot, ref_ddot, held);
    nina_step(b, q_load, q_motor, ref, ref_dot, ref_ddot, tau_b);
  }
  for (j = 0; j < NINA_NUM_JOINTS; ++j) {
    prev_load[j] = q_load[j];
    prev_motor[j] = q_motor[j];
  }
  Sample(100, q_load, q_motor, ref, ref_dot, ref_ddot);
  spoil(q_load, q_motor, ref, ref_dot);
  for (j = 0; j < NINA_NUM_JOINTS; ++j) tau[j] = 12345.0;
  if (nina_step(a, q_load, q_motor, ref, ref_dot, ref_ddot, tau) != code)
    return Fail("a lost sample was not flagged with its code");
  for (j = 0; j < NINA_NUM_JOINTS; ++j) {
    if (tau[j] != held[j]) return Fail("a refused step did not hold the last torques");
  }
  Sample(101, q_load, q_motor, ref, ref_dot, ref_ddot);
  if (nina_step(a, q_load, q_motor, ref, ref_dot, ref_ddot, tau) != NINA_STEP_OK)
    return Fail("the step after a refused one was refused");
  for (j = 0; j < NINA_NUM_JOINTS; ++j) {
    v_load[j] = (q_load[j] - prev_load[j]) / (2.0 * NINA_SAMPLE_TIME);
    v_motor[j] = (q_motor[j] - prev_motor[j]) / (2.0 * NINA_SAMPLE_TIME);
  }
  nina_step_with_velocity(b, q_load, q_motor, v_load, v_motor, ref, ref_dot, ref_ddot, tau_b);
  for (j = 0; j < NINA_NUM_JOINTS; ++j) {
    if (tau[j] != tau_b[j]) return Fail("after a lost sample: not the state before it, or not "
                                        "differenced over the gap");
  }
  return 0;
}

/* A refused first step holds zero torque, and the next accepted one is still the first (zero
 * velocity, beta_r(0) from its measurement). A NaN reference acceleration is accepted: NINA
 * does not use it. */
static int CheckRefusedFirstStep(void) {
  double a[NINA_STATE_DOUBLES], b[NINA_STATE_DOUBLES];
  double q_load[NINA_NUM_JOINTS], q_motor[NINA_NUM_JOINTS], ref[NINA_NUM_JOINTS];
  double ref_dot[NINA_NUM_JOINTS], ref_ddot[NINA_NUM_JOINTS], tau[NINA_NUM_JOINTS];
  double tau_b[NINA_NUM_JOINTS];
  int j;
  nina_reset(a);
  nina_reset(b);
  Sample(0, q_load, q_motor, ref, ref_dot, ref_ddot);
  q_motor[0] = NAN;
  if (nina_step(a, q_load, q_motor, ref, ref_dot, ref_ddot, tau) != NINA_STEP_INPUT_NOT_FINITE)
    return Fail("a NaN first measurement not flagged");
  for (j = 0; j < NINA_NUM_JOINTS; ++j) {
    if (tau[j] != 0.0) return Fail("a refused first step did not hold zero torque");
  }
  Sample(1, q_load, q_motor, ref, ref_dot, ref_ddot);
  ref_ddot[0] = NAN;
  if (nina_step(a, q_load, q_motor, ref, ref_dot, ref_ddot, tau) != NINA_STEP_OK)
    return Fail("a step refused for the unused ref_ddot");
  nina_step(b, q_load, q_motor, ref, ref_dot, ref_ddot, tau_b);
  for (j = 0; j < NINA_NUM_JOINTS; ++j) {
    if (tau[j] != tau_b[j]) return Fail("the step after a refused first one was not the first");
  }
  return 0;
}

static int CheckRefusedSteps(void) {
  int status = CheckLostSample(NanLoad, NINA_STEP_INPUT_NOT_FINITE);
  if (status == 0) status = CheckLostSample(InfMotor, NINA_STEP_INPUT_NOT_FINITE);
  if (status == 0) status = CheckLostSample(NanRef, NINA_STEP_INPUT_NOT_FINITE);
  if (status == 0) status = CheckLostSample(MinusInfRefDot, NINA_STEP_INPUT_NOT_FINITE);
  if (status == 0) status = CheckLostSample(HugeLoad, NINA_STEP_RESULT_NOT_FINITE);
  if (status == 0) status = CheckRefusedFirstStep();
  if (status == 0) printf("refused steps: flagged, torques held, state kept, gap differenced\n");
  return status;
}

int main(void) {
  const size_t bytes = nina_state_size();
  double *first = (double *)malloc(sizeof(double) * kSteps * NINA_NUM_JOINTS);
  double *second = (double *)malloc(sizeof(double) * kSteps * NINA_NUM_JOINTS);
  void *state = malloc(bytes);
  int status = 0;
  if (first == NULL || second == NULL || state == NULL) return 2;
  if (bytes != sizeof(double) * NINA_STATE_DOUBLES) {
    fprintf(stderr, "nina_state_size() = %lu, expected %lu\n", (unsigned long)bytes,
            (unsigned long)(sizeof(double) * NINA_STATE_DOUBLES));
    status = 1;
  }
  if (status == 0) status = Run(state, first);
  if (status == 0) status = Run(state, second);
  if (status == 0 && memcmp(first, second, sizeof(double) * kSteps * NINA_NUM_JOINTS) != 0) {
    fprintf(stderr, "a reset did not reproduce the torques\n");
    status = 1;
  }
  if (status == 0) { /* the same run from a state buffer at an odd address */
    unsigned char *bytes_buffer = (unsigned char *)malloc(bytes + 1);
    if (bytes_buffer == NULL) return 2;
    status = Run(bytes_buffer + 1, second);
    if (status == 0 && memcmp(first, second, sizeof(double) * kSteps * NINA_NUM_JOINTS) != 0) {
      fprintf(stderr, "a state buffer at an odd address gave other torques\n");
      status = 1;
    }
    free(bytes_buffer);
  }
  if (status == 0) status = CheckRefusedSteps();
  if (status == 0) {
    printf("%d joint(s), %d steps clean, last torque %.6g N m\n", NINA_NUM_JOINTS, kSteps,
           first[kSteps * NINA_NUM_JOINTS - 1]);
  }
  free(state);
  free(second);
  free(first);
  return status;
}

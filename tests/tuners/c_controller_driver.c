/* Drives an exported C controller (ninatune export --format c-controller, default names)
 * for the compile test (c_controller_compile_test.sh), built with -fsanitize=address,undefined:
 * the state buffer is malloc'ed at exactly nina_state_size() bytes, so a read or write past
 * the state is an ASan error. Checks: the state size matches NINA_STATE_DOUBLES, every
 * torque is finite, and a reset gives the same torques again (all state is in the buffer).
 * Exit 0 when clean. */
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
    nina_step(state, q_load, q_motor, ref, ref_dot, ref_ddot, tau);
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
  if (status == 0) {
    printf("%d joint(s), %d steps clean, last torque %.6g N m\n", NINA_NUM_JOINTS, kSteps,
           first[kSteps * NINA_NUM_JOINTS - 1]);
  }
  free(state);
  free(second);
  free(first);
  return status;
}

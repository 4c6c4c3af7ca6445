#pragma once
// Spring forces and damped Verlet in one pass over the masses, for the usual
// case (all six families on, masses whose springs stay inside the cloth):
// each mass's force is summed in registers and its next position written,
// with no force arrays stored and reloaded. Internal to the stepper (step.cpp).
#include <cstddef>

#include "clothsim/cloth_model.h"
#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN

struct FusedInputs {
  const double *x, *y, *z;                 // positions now
  double *next_x, *next_y, *next_z;        // positions one step ago, overwritten with the next
  const double *wind_x, *wind_y, *wind_z;  // per-mass wind force, or null
  const double* free_weight;
  const double* rest[spring_family_count];
  const float* alive[spring_family_count];
  std::ptrdiff_t offset[spring_family_count];
  double ks, keep, dt2_over_m;
  double external[3];
};

// Whether forces_verlet_carried() applies: the families along a row (offsets
// 1 and 2) where the model puts them, 0 and 4.
bool carries_row_springs(const ClothModel& model);

// Masses [begin, end), a multiple of lane_count (lanes.h) of them, with begin
// >= the largest offset and end + lane_count <= n - the largest offset: the
// springs along a row are computed once (each vector of them serves its masses
// as end a, and, shifted by the offset, the masses before as end b), the others at both ends. Sums in
// verlet()'s order with the formulas of step_formulas.h: the same bits as
// forces_verlet_twice().
void forces_verlet_carried(const FusedInputs& in, int begin, int end);

// Masses [begin, end), any number: each spring computed at both its ends.
void forces_verlet_twice(const FusedInputs& in, int begin, int end);

CLOTHSIM_SIMD_END

#pragma once
// Provot 1995's constraint over the grid's spring families: no spring longer
// than 1.1 rest, family by family in slot order (Gauss-Seidel, as the
// original: each correction sees the ones before it). Internal to the
// stepper (step.cpp); enforce_provot() in step.h is the public entry.
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN

// Families [first, last) swept whole, one after another, in slot order.
// Returns the springs it corrected.
int provot_sweep_families(const ClothModel& model, ClothState& state, int first, int last);

// Part `part` of `parts` of one family's sweep: whole chains of springs that
// no correction crosses, so the parts may run at once with the bits of the
// whole family's sweep. Returns the springs it corrected.
int provot_family_part(const ClothModel& model, ClothState& state, int family, int part, int parts);

// Whether provot_family_part() can split every family into chains.
bool provot_splits(const ClothModel& model);

CLOTHSIM_SIMD_END

#pragma once
// Part 4's self-collision over the spatial hash's crowded buckets: the
// kernel of step.cpp's self-collision stage. Internal to the stepper.
#include "clothsim/spatial_hash.h"
#include "clothsim/step.h"
#include "simd_target.h"

CLOTHSIM_SIMD_BEGIN

// Every pair of masses in one box closer than 2 * thickness pushes both
// apart; each free mass then moves by the average of its pushes /
// simulation_steps. Over crowded_ranges()[buckets.begin .. buckets.end) of
// ws.hash, built from state.position this step; buckets share no masses, so
// threads may take disjoint ranges. Each mass's pushes add up in the order of
// its neighbours' indices (self_collision_test: to the bit).
void self_collide_buckets(const ClothModel& model, const SimParams& params, ClothState& state,
                          StepWorkspace& ws, SpatialHash::Range buckets);

CLOTHSIM_SIMD_END

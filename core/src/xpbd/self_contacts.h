#pragma once
// The xpbd solver's self-collision: a neighbour list of mass pairs within
// the contact distance plus a margin, built from a hash grid, and the
// contacts of those pairs projected in list order (Gauss-Seidel).
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/xpbd.h"

namespace clothsim::xpbd {

// Whether the list built at ws.built_at still holds every pair that can be
// in contact at `state`: no two masses have moved more than the margin
// closer since, as every mass moved at most margin / 2, or all their
// displacements fit in a box of diagonal margin.
bool neighbours_still_valid(const ClothState& state, const XpbdWorkspace& ws, const XpbdContactRule& rule);

// Rebuilds the list at the state's positions: pairs i < j within
// rule.distance + rule.margin, except grid neighbours (a spring's length
// apart at most, one row or column away), each with its contact distance,
// min(rule.distance, the pair's rest distance), in (i, j) order. On one
// thread; a team builds it in the steps below, in this order, with barriers
// between them (xpbd_step.cpp).
void build_neighbours(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                      XpbdWorkspace& ws);

// 1 (one thread): the masses sorted into cells of the hash grid, scratch sized for `threads`.
void sort_into_cells(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                     XpbdWorkspace& ws, int threads);
// 2 (each thread its share of the masses): the pairs found from masses
// [begin, end), each pair once, into the thread's own buffer; their built_at.
void find_pairs(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, XpbdWorkspace& ws,
                int thread, int begin, int end);
// 3 (one thread): every thread's pairs into the list, grouped by i; has_neighbours.
void gather_pairs(XpbdWorkspace& ws, int threads);
// 4 (each thread its share of the masses): the pairs of i in [begin, end)
// ordered by j, with their contact distances.
void order_pairs(const ClothModel& model, const XpbdContactRule& rule, XpbdWorkspace& ws, int begin, int end);
// 5 (one thread): the list marked built.
void finish_build(XpbdWorkspace& ws);

// Every listed pair's contact in list order; state.last_position holds the
// positions at the substep's start, for friction.
void project_contacts(const ClothModel& model, ClothState& state, const XpbdWorkspace& ws, double friction);

}  // namespace clothsim::xpbd

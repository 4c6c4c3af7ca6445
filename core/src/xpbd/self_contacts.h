#pragma once
// The xpbd solver's self-collision: a neighbour list of mass pairs within
// the contact distance plus a margin, built from a hash grid, and the
// contacts of those pairs projected in list order (Gauss-Seidel).
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/stage_team.h"
#include "clothsim/xpbd.h"

namespace clothsim::xpbd {

// Whether the list built at ws.built_at still holds every pair that can be
// in contact now: no two masses have moved more than the margin closer
// since, as every mass moved at most margin / 2, or all their displacements
// fit in a box of diagonal margin. From the displacements since built_at
// that the team's threads found over their shares of the masses,
// ws.thread_displacements[0, threads) (each thread reads the masses it
// moved), or on one thread from `state`.
bool neighbours_still_valid(const XpbdWorkspace& ws, const XpbdContactRule& rule, int threads);
bool neighbours_still_valid(const ClothState& state, const XpbdWorkspace& ws, const XpbdContactRule& rule);
// The displacements of masses [begin, end) since `at`; two joined; and
// whether no two masses moved more than `margin` closer for them: every
// mass within margin / 2 of `at`, or the box's diagonal within margin.
Displacements displacements_since(const ClothState& state, const Coords& at, int begin, int end);
Displacements joined(const Displacements& a, const Displacements& b);
bool closed_in_less_than(const Displacements& d, double margin);
// The same for the candidates and their slack: whether a list made from
// them at `state` is the list a search at `state` finds.
// It needs the same cloth and rule as the search.
bool candidates_still_valid(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                            const XpbdWorkspace& ws);
// The same from the threads' displacements since candidates_at.
bool candidates_still_valid(const ClothModel& model, const XpbdContactRule& rule, const XpbdWorkspace& ws,
                            int threads);

// How much farther a search reaches: the rule's slack where the last
// search's candidates were mended (mend_candidates), or at a frame's start
// where no two masses closed in by more than it since the last list (a
// cloth at rest or nearly), so later lists come from its candidates; none
// otherwise: while most masses move (a fold falling onto itself) the
// candidates would not be mended and the wider search would not pay.
double search_slack(const ClothState& state, const XpbdWorkspace& ws, const XpbdContactRule& rule,
                    bool frame_start);

// Searches the grid for the candidates at the state's positions, reaching
// `slack` farther, and makes the list from them. On one thread; a team
// does it in the steps below, in this order, with barriers between them
// (xpbd_step.cpp).
void build_neighbours(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                      XpbdWorkspace& ws, double slack = 0.0);

// The search. Candidates are the pairs i < j within rule.distance +
// rule.margin + slack, except grid neighbours (a spring's length apart at
// most, one row or column away), each with its contact distance,
// min(rule.distance, the pair's rest distance), in (i, j) order.
// 1 (one thread): the grid placed around the cloth, scratch sized for `threads`;
void place_cells(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, double slack,
                 XpbdWorkspace& ws, int threads);
// (each thread its share of the masses) the cells of masses [begin, end);
void find_cells(const ClothState& state, XpbdWorkspace& ws, int begin, int end);
// (one thread) the masses sorted by cell.
void sort_by_cell(const ClothModel& model, const ClothState& state, XpbdWorkspace& ws);
// The three on one thread.
void sort_into_cells(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                     double slack, XpbdWorkspace& ws);
// 2 (each thread entries of its own, in any shares): the pairs found from
// the masses of entries [begin, end) (sort_by_cell's order), each pair
// once, added to the thread's own buffer; their candidates_at.
void find_pairs(const XpbdContactRule& rule, XpbdWorkspace& ws, int thread, int begin, int end);
// 3 (one thread): every thread's pairs into the candidates, grouped by i.
void gather_pairs(XpbdWorkspace& ws, int threads);
// 4 (each thread its share of the masses): the candidates of i in [begin,
// end) ordered by j.
void order_pairs(XpbdWorkspace& ws, int begin, int end);
// 5 (one thread): the candidates marked searched.
void finish_search(XpbdWorkspace& ws);

// The list at `state` (one thread): the candidates within distance + margin
// now, in their order, with their contact distances; has_neighbours;
// built_at. With valid candidates (candidates_still_valid) it is the list a
// search at `state` finds.
void select_pairs(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, XpbdWorkspace& ws);
// The same by a team of `threads`: each thread its share of the masses
// (selection_share: as many candidates each), into its own part
// (select_share), then the parts joined in order on one thread (join_selections).
Range selection_share(const XpbdWorkspace& ws, int thread, int threads);
void select_share(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, XpbdWorkspace& ws,
                  int thread, Range masses);
void join_selections(const ClothState& state, XpbdWorkspace& ws, int threads);

// The candidates mended where they stop holding (candidates_still_valid):
// each mass more than slack / 2 from its candidates_at gets its candidates
// found again at its position now, its own candidates_at, on the search's
// grid and among the masses mended before; the others keep theirs. A pair
// not among the candidates is then still farther apart than the search's
// reach at the two masses' candidates_at, so a list made from them is again
// the list a search finds. On one thread. False, leaving them for a search,
// where the search reached no slack, the rule changed or too many masses
// moved since the search.
bool mend_candidates(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                     XpbdWorkspace& ws);

// The list brought up to date mid-frame, when it no longer holds
// (neighbours_still_valid): each mass that moved more than margin / 2
// since its pairs were found gets them found again at its position now, its
// own built_at; the list keeps the other masses' pairs. A pair not listed
// is then still more than distance + margin apart at the two masses'
// built_at, so the list holds again. On one thread. Only where the grid's
// entries are at the list's built_at (a search made the list) and few masses
// moved; false otherwise, leaving the list alone for a search.
bool update_neighbours(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                       XpbdWorkspace& ws);

// Every listed pair's contact in list order; state.last_position holds the
// positions at the substep's start, for friction.
void project_contacts(const ClothModel& model, ClothState& state, const XpbdWorkspace& ws, double friction);

}  // namespace clothsim::xpbd

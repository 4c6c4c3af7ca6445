#pragma once
// The xpbd solver (docs/solvers.md): each step of params.dt() is one
// substep of Macklin et al.'s "Small Steps" (SCA 2019): a damped Verlet
// prediction under gravity and wind, one Gauss-Seidel pass over the springs
// as compliant distance constraints (XPBD, MIG 2016) with the 10% stretch
// limit as a hard one, self-contacts from a neighbour list, then the
// colliders and tearing.
#include <array>
#include <cstdint>
#include <vector>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/sim_params.h"

namespace clothsim {

// Steps per frame the xpbd solver takes where a scene sets no
// simulation_steps: at least xpbd_min_substeps, and enough that a mass at
// xpbd_reference_speed moves at most the contact rule's max_move in one
// substep, so a fine or thin cloth gets more (docs/solvers.md has the
// quality they give).
inline constexpr int xpbd_min_substeps = 8;
inline constexpr double xpbd_reference_speed = 4.0;  // m/s: a fall of 0.8 m
int xpbd_default_substeps(const ClothSpec& cloth, int frames_per_sec);

// How the xpbd solver keeps the cloth off itself (docs/solvers.md).
struct XpbdContactRule {
  double distance = 0;  // m: two masses not joined by a spring stay this far apart
  double margin = 0;    // m: neighbour lists hold pairs within distance + margin
  double max_move = 0;  // m: a mass with neighbours moves at most this far in a substep's prediction
  double slack = 0;     // m: a frame's search reaches this much farther, for later frames to reuse
};

// distance = max(2 thickness, 0.9 x the grid spacing): 2 thickness where
// that is enough to hold, else close enough that no mass fits through a
// cell of the grid (the farthest point of a cell stretched to the limit is
// 0.78 spacings from its nearest corner); margin = distance / 2 (lists
// that stop holding are brought up to date cheaply, so short ones pay);
// max_move = distance / 2, so two masses close in by at most one distance a
// substep and no contact is stepped over; slack = margin / 2.
XpbdContactRule xpbd_contact_rule(const ClothModel& model);
// The same rule for a cloth not built yet.
XpbdContactRule xpbd_contact_rule(const ClothSpec& cloth);

// How far masses moved since some positions: the farthest move (squared)
// and the box of their displacements.
struct Displacements {
  double farthest2 = 0.0;
  std::array<double, 3> low{}, high{};
};

// What the xpbd solver keeps between substeps: its neighbour list and the
// positions it was built at. Sized on the first xpbd step; no allocation
// after that unless the list outgrows its capacity.
struct XpbdWorkspace {
  // pairs (i[k], j[k]) and their contact distances (m)
  struct Selection {
    std::vector<int> i, j;
    std::vector<double> distance;
  };
  // pairs (pair_i[k], pair_j[k]), i < j, within distance + margin at the
  // build, sorted by i then j, and their contact distance (m)
  std::vector<int> pair_i, pair_j;
  std::vector<double> pair_distance;
  std::vector<std::uint8_t> has_neighbours;  // per mass: in some pair (its prediction is capped)
  Coords built_at;                           // per mass: its position when its pairs were found
  bool built = false;
  // each thread's masses' displacements since built_at, joined on one
  // thread: each thread reads the positions it wrote
  std::vector<Displacements> thread_displacements;
  std::uint64_t builds = 0;  // lists made since the workspace was made (a test reads it)
  // A list brought up to date mid-frame (update_neighbours, self_contacts.h):
  // the masses whose pairs were found again, at a built_at of their own,
  // since the grid was made; per mass, 1 for those and 2 for the ones of
  // the update under way. grid_at_list: the grid's entries are at built_at
  // (but for those masses), the list having been selected at the search's state.
  std::vector<int> moved_since_grid;
  std::vector<std::uint8_t> moved_mark;
  // the same masses as (cell << 32 | mass) in order, at their built_at
  std::vector<std::uint64_t> moved_by_cell;
  bool grid_at_list = false, grid_fresh = false;  // grid_fresh: made since the list
  std::uint64_t updates = 0;                      // lists brought up to date since the workspace was made
  // the pairs updates added, (i, j) in order, after the list's own (its
  // pairs of a moved mass stay: a pair listed but apart is no contact)
  Selection added;
  std::vector<int> moving;                 // an update's masses
  std::vector<std::uint64_t> found_pairs;  // their pairs (i << 32 | j)
  std::vector<std::size_t> added_order;    // merging one update's pairs into the earlier ones'
  Selection added_sorted;
  // the pairs the last grid search found, within distance + margin +
  // candidate_slack of each other at candidates_at, in the list's order:
  // while no two masses have closed in by more than the slack since, every
  // list is made from them. Mass i's are (i, candidate_j[k]) for k in
  // [pair_start[i], pair_start[i + 1]).
  std::vector<int> candidate_j;
  Coords candidates_at;
  double candidate_slack = 0.0;
  // what the candidates depend on besides the positions
  struct SearchBasis {
    double distance = 0.0, margin = 0.0, width = 0.0, height = 0.0;
    int num_width_points = 0, particle_count = 0;
    bool operator==(const SearchBasis&) const = default;
  } candidate_basis;
  bool searched = false;
  std::uint64_t searches = 0;  // grid searches since the workspace was made
  // Candidates mended since the search (mend_candidates, self_contacts.h):
  // the masses whose candidates were found again at a candidates_at of
  // their own (their grid entries are behind), marked per mass, and the
  // same masses as (cell << 32 | mass) in order, looked up by cell.
  std::vector<int> mended;
  std::vector<std::uint8_t> mended_mark;
  std::vector<std::uint64_t> mended_by_cell;
  std::uint64_t mends = 0;            // candidates mended since the workspace was made
  std::uint64_t mends_at_search = 0;  // mends before the last search
  // a mend's masses, the pairs it found, and the candidates it merges into
  std::vector<int> mending;
  std::vector<std::uint64_t> mend_pairs;
  std::vector<int> merged_j;
  std::vector<std::size_t> merged_start;
  // the grid behind the search: a box of cells around the cloth, the masses
  // sorted by cell (the z cells of one x, y column in a row), each entry
  // with its own copy of the position so a cell's masses are read in a row
  std::array<double, 3> grid_origin{};
  double cell_size = 0.0;
  std::array<std::uint32_t, 3> grid_cells{};            // along x, y, z
  std::vector<std::uint32_t> mass_cell, mass_entry;     // per mass: its cell, its entry
  std::vector<std::uint32_t> cell_start, cell_entries;  // per cell: first entry; per entry: the mass
  std::vector<int> entry_column, entry_row;             // per entry: the mass's place in the grid
  Coords entry_position;
  // each thread's pairs (i << 32 | j) found in a search, and where each
  // i's candidates start (and a cursor for filling them)
  std::vector<std::vector<std::uint64_t>> thread_pairs;
  std::vector<std::size_t> pair_start, pair_fill;
  // each thread's part of a list being made: pairs of its masses (in order)
  std::vector<Selection> thread_selected;
  // per cloth row: the last limit-only sweep that moved one of its masses
  // (distance_constraints.h, RowTouches), and how many sweeps there were
  std::vector<std::uint64_t> row_touched_at;
  std::uint64_t limit_sweeps = 0;
  // tethers (long-range attachments): mass i's k-th pin tether_pin[k n + i]
  // and its length tether_length[k n + i], k < tether_count (every mass
  // has as many; a pinned mass is its own pin at an infinite length); made
  // again when the pins change
  int tether_count = 0;
  std::vector<int> tether_pin;
  std::vector<double> tether_length;
  std::vector<std::uint8_t> tethered_pins;  // the model's pinned flags they were made for
};

// Contact push and friction for one pair (pure, for tests): moves pi and pj
// (inverse-mass shares wi, wj in {0, 1}) apart to `distance` along their
// line, and removes `friction` of their relative sliding since pi0, pj0 (the
// positions at the substep's start). Returns whether they were in contact.
bool xpbd_contact(Vec3& pi, Vec3& pj, const Vec3& pi0, const Vec3& pj0, double wi, double wj, double distance,
                  double friction);

// One spring as a distance constraint (pure, for tests): moves pa and pb
// (free weights wa, wb in {0, 1}) by one XPBD projection with stiffness
// gain = w k h^2 (w the inverse mass), then no farther apart than 1.1 rest.
void xpbd_distance(Vec3& pa, Vec3& pb, double wa, double wb, double rest_length, double gain, bool compliant);

}  // namespace clothsim

#pragma once
// The springs as XPBD distance constraints, swept family by family in two
// colours each (independent sets: no two springs of a colour share a mass),
// so one sweep of a colour is Gauss-Seidel and its springs may run in any
// order, in vectors or on several threads, with the same bits.
#include <cstdint>

#include "../simd_target.h"
#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/sim_params.h"
#include "clothsim/xpbd.h"

CLOTHSIM_SIMD_BEGIN
namespace xpbd {

// What one substep's constraint sweeps need besides the cloth.
struct ConstraintGains {
  double gain = 0;  // w k h^2: the spring's stiffness over the substep, per unit inverse-mass share
  bool compliant[spring_family_count] = {};  // family enabled: the compliant step; else only the 10% limit
};
ConstraintGains constraint_gains(const ClothModel& model, const SimParams& params);

// Which cloth rows a substep's limit-only sweeps moved, so a later sweep
// leaves the springs whose masses nothing moved since an earlier sweep
// found them within the limit (the same bits as projecting them).
struct RowTouches {
  std::uint64_t* touched_at;  // per cloth row: the last sweep that moved one of its masses
  std::uint64_t sweep;        // this sweep's number, one more than the last's
  bool first;                 // the substep's first: the other stages moved any mass
};

// Rows [row_begin, row_end) of one colour of family f: the springs whose
// slot a lies in those rows. A limit-only sweep (a disabled family, or gain
// 0) leaves the rows whose springs are all within the limit, and returns
// how many rows had a spring more than 1% past it; a compliant one 0.
// `touches`, for limit-only sweeps: the rows it moves are marked, and a
// row whose masses no sweep moved since the last one is left unchecked.
int sweep_family_colour(const ClothModel& model, const ConstraintGains& gains, ClothState& state, int family,
                        int colour, int row_begin, int row_end, RowTouches* touches = nullptr);

// The rows a colour of family f has springs in, as [begin, end): all rows
// with slots, for a family along rows (its colours alternate along x).
struct RowSpan {
  int begin, end;
};
RowSpan family_rows(const ClothModel& model, int family);

// The cloth's rows cut for the sweeps into blocks that share no mass, each
// swept whole (every family, colour by colour) by one thread at once as the
// others sweep theirs, and the bands between them, two rows of slots each,
// swept after the blocks. A spring belongs to the block or band of its
// slot a's row: a block's springs end at least a row short of the next
// block's masses (a spring spans at most two rows). So a sweep needs two
// barriers, not one a colour. The count is the cloth's (a power of two,
// blocks of at least sweep_block_min_rows rows), not the team's, so any
// thread count sweeps in the same order and gives the same bits.
inline constexpr int sweep_block_min_rows = 24;
int sweep_block_count(const ClothModel& model);
RowSpan sweep_block(const ClothModel& model, int block);
RowSpan sweep_band(const ClothModel& model, int band);  // between blocks band and band + 1

// Every family, colour by colour, over the springs whose slot a lies in rows
// [row_begin, row_end): what sweep_family_colour() returns, summed.
int sweep_rows(const ClothModel& model, const ConstraintGains& gains, ClothState& state, RowSpan rows,
               RowTouches* touches = nullptr);

// Long-range attachments (Kim, Chentanez and Müller 2012): each free mass
// no farther from each of its nearest pins (up to tether_pins_per_mass) than
// 1.1 x their rest distance, which the 10% limit on every spring implies
// (no path of springs between them is longer) but a pass over the springs
// reaches only a few springs from the pin. Made for the model's pins now.
inline constexpr int tether_pins_per_mass = 4;
void make_tethers(const ClothModel& model, XpbdWorkspace& ws);
// Masses [begin, end) pulled back within their tethers (the pins do not move).
void pull_tethers(ClothState& state, const XpbdWorkspace& ws, int begin, int end);

}  // namespace xpbd
CLOTHSIM_SIMD_END

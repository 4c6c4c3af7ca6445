#include "fused_forces.h"

#include "step_formulas.h"

CLOTHSIM_SIMD_BEGIN

bool carries_row_springs(const ClothModel& model) {
  return model.spring_families[0].offset == 1 && model.spring_families[4].offset == 2;
}

namespace {

// Family f's springs at slots s .. s + lane_count - 1: the forces on their ends a.
[[gnu::always_inline]] inline Force3T<Lanes> springs_at(const FusedInputs& in, int f, std::ptrdiff_t s) {
  const std::ptrdiff_t off = in.offset[f];
  Lanes ax, ay, az, bx, by, bz, rest;
  FloatLanes alive;
  load_lanes(ax, in.x + s), load_lanes(ay, in.y + s), load_lanes(az, in.z + s);
  load_lanes(bx, in.x + s - off), load_lanes(by, in.y + s - off), load_lanes(bz, in.z + s - off);
  load_lanes(rest, in.rest[f] + s), load_lanes(alive, in.alive[f] + s);
  return hooke<Lanes>(bx - ax, by - ay, bz - az, rest, widened(alive), in.ks);
}

// Slots shift .. shift + lane_count - 1 of the two consecutive vectors now and next.
[[gnu::always_inline]] inline Force3T<Lanes> joined(const Force3T<Lanes>& now, const Force3T<Lanes>& next, int shift) {
  return {joined_lanes(now.x, next.x, shift), joined_lanes(now.y, next.y, shift), joined_lanes(now.z, next.z, shift)};
}

template <bool with_wind>
[[gnu::noinline]] void carried(const FusedInputs& in, int begin, int end) {
  const double keep = in.keep, dt2_over_m = in.dt2_over_m;
  // the row families' springs at the block's own slots, computed as the block ahead last time
  Force3T<Lanes> row1 = springs_at(in, 0, begin), row2 = springs_at(in, 4, begin);
  for (int p = begin; p < end; p += lane_count) {
    Lanes fx = Lanes{} + in.external[0], fy = Lanes{} + in.external[1], fz = Lanes{} + in.external[2];
    if constexpr (with_wind) {
      Lanes wx, wy, wz;
      load_lanes(wx, in.wind_x + p), load_lanes(wy, in.wind_y + p), load_lanes(wz, in.wind_z + p);
      fx += wx, fy += wy, fz += wz;
    }
    // as end a of the family's springs at slots p .., then end b of those at p + offset ..
    auto add = [&](const Force3T<Lanes>& as_a, const Force3T<Lanes>& as_b) {
      fx = (fx + as_a.x) - as_b.x, fy = (fy + as_a.y) - as_b.y, fz = (fz + as_a.z) - as_b.z;
    };
    // (each block ahead computed where it is first used: fewer vectors live at once)
    const Force3T<Lanes> row1_ahead = springs_at(in, 0, p + lane_count);
    add(row1, joined(row1, row1_ahead, 1));
    row1 = row1_ahead;
    for (int f = 1; f < 4; ++f) add(springs_at(in, f, p), springs_at(in, f, p + in.offset[f]));
    const Force3T<Lanes> row2_ahead = springs_at(in, 4, p + lane_count);
    add(row2, joined(row2, row2_ahead, 2));
    row2 = row2_ahead;
    add(springs_at(in, 5, p), springs_at(in, 5, p + in.offset[5]));
    Lanes x, y, z, before_x, before_y, before_z, w;
    load_lanes(x, in.x + p), load_lanes(y, in.y + p), load_lanes(z, in.z + p);
    load_lanes(before_x, in.next_x + p), load_lanes(before_y, in.next_y + p), load_lanes(before_z, in.next_z + p);
    load_lanes(w, in.free_weight + p);
    store_lanes(in.next_x + p, verlet_position(x, before_x, w, keep, fx, dt2_over_m));
    store_lanes(in.next_y + p, verlet_position(y, before_y, w, keep, fy, dt2_over_m));
    store_lanes(in.next_z + p, verlet_position(z, before_z, w, keep, fz, dt2_over_m));
  }
}

template <bool with_wind>
[[gnu::noinline]] void twice(const FusedInputs& in, int begin, int end) {
  const double *x = in.x, *y = in.y, *z = in.z;
  double *nx = in.next_x, *ny = in.next_y, *nz = in.next_z;
  const double *wx = in.wind_x, *wy = in.wind_y, *wz = in.wind_z;
  const double* free_weight = in.free_weight;
  // named, not indexed: GCC turns an array of pointers into gathers
  const double *r0 = in.rest[0], *r1 = in.rest[1], *r2 = in.rest[2], *r3 = in.rest[3], *r4 = in.rest[4],
               *r5 = in.rest[5];
  const float *l0 = in.alive[0], *l1 = in.alive[1], *l2 = in.alive[2], *l3 = in.alive[3], *l4 = in.alive[4],
              *l5 = in.alive[5];
  const std::ptrdiff_t o0 = in.offset[0], o1 = in.offset[1], o2 = in.offset[2], o3 = in.offset[3],
                       o4 = in.offset[4], o5 = in.offset[5];
  const double ks = in.ks, keep = in.keep, dt2_over_m = in.dt2_over_m;
  const double ex = in.external[0], ey = in.external[1], ez = in.external[2];
  // next_* alias none of the inputs, and mass p writes only its own (ivdep:
  // __restrict on these copies made GCC 12 give up on the loop)
#pragma GCC ivdep
  for (int p = begin; p < end; ++p) {
    double fx = with_wind ? ex + wx[p] : ex;
    double fy = with_wind ? ey + wy[p] : ey;
    double fz = with_wind ? ez + wz[p] : ez;
    // as end a of the family's spring at slot p, then end b of the one at p + offset
    auto add_family = [&](const double* rest, const float* alive, std::ptrdiff_t off) {
      const Force3T<double> as_a = spring_force(x, y, z, p, off, rest, alive, ks);
      const Force3T<double> as_b = spring_force(x, y, z, p + off, off, rest, alive, ks);
      fx = (fx + as_a.x) - as_b.x;
      fy = (fy + as_a.y) - as_b.y;
      fz = (fz + as_a.z) - as_b.z;
    };
    add_family(r0, l0, o0);
    add_family(r1, l1, o1);
    add_family(r2, l2, o2);
    add_family(r3, l3, o3);
    add_family(r4, l4, o4);
    add_family(r5, l5, o5);
    const double w = free_weight[p];
    nx[p] = verlet_position(x[p], nx[p], w, keep, fx, dt2_over_m);
    ny[p] = verlet_position(y[p], ny[p], w, keep, fy, dt2_over_m);
    nz[p] = verlet_position(z[p], nz[p], w, keep, fz, dt2_over_m);
  }
}

}  // namespace

void forces_verlet_carried(const FusedInputs& in, int begin, int end) {
  if (in.wind_x)
    carried<true>(in, begin, end);
  else
    carried<false>(in, begin, end);
}

void forces_verlet_twice(const FusedInputs& in, int begin, int end) {
  if (in.wind_x)
    twice<true>(in, begin, end);
  else
    twice<false>(in, begin, end);
}

CLOTHSIM_SIMD_END

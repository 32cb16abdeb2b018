// SPDX-License-Identifier: MIT
/// \file
/// \brief The parts of a velocity-Verlet step that touch each particle (or wall) alone: the
///        walls' motion, the first half kick with the drift, and the liquid shares of Eq. 5.
///        system::step() calls them in order (system.hpp, "Step").
#pragma once

#include <capillary/require_cxx17.hpp>

#include <capillary/dem/walls.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace capillary::dem {

/// Moves the walls with their velocities: p += dt v (a cylinder's z range with it).
template <class S>
void move_walls(std::vector<wall<S>>& walls, S dt) noexcept {
  for (auto& w : walls) {
    w.px += dt * w.vx; w.py += dt * w.vy; w.pz += dt * w.vz;
    w.z_bottom += dt * w.vz; w.z_top += dt * w.vz;
  }
}

/// The particle arrays the first half kick and drift read and write.
template <class S>
struct drift_view {
  S* x[3];           ///< positions (drifted)
  S* v[3];           ///< velocities (kicked)
  S* w[3];           ///< angular velocities (kicked)
  const S* f[3];     ///< forces
  const S* t[3];     ///< torques
  const S* inv_m;    ///< 1 / mass
  const S* inv_I;    ///< 1 / moment of inertia
  const S* x0[3];    ///< positions at the last list build
};

/// First half kick and drift of particles [lo, hi): v += dt/2 F/m, w += dt/2 T/I,
/// x += dt v. Returns their largest squared displacement since the last list build.
template <class S>
S half_kick_and_drift(const drift_view<S>& p, std::ptrdiff_t lo, std::ptrdiff_t hi, S dt) noexcept {
  const S hdt = S(0.5) * dt;
  S* xs = p.x[0]; S* ys = p.x[1]; S* zs = p.x[2];
  S* vxs = p.v[0]; S* vys = p.v[1]; S* vzs = p.v[2];
  S* wxs = p.w[0]; S* wys = p.w[1]; S* wzs = p.w[2];
  const S* fxs = p.f[0]; const S* fys = p.f[1]; const S* fzs = p.f[2];
  const S* txs = p.t[0]; const S* tys = p.t[1]; const S* tzs = p.t[2];
  const S* im = p.inv_m; const S* iI = p.inv_I;
  const S* x0 = p.x0[0]; const S* y0 = p.x0[1]; const S* z0 = p.x0[2];
  S maxd2 = 0;
  for (std::ptrdiff_t i = lo; i < hi; ++i) {
    const S a = hdt * im[i], b = hdt * iI[i];
    vxs[i] += a * fxs[i]; vys[i] += a * fys[i]; vzs[i] += a * fzs[i];
    wxs[i] += b * txs[i]; wys[i] += b * tys[i]; wzs[i] += b * tzs[i];
    xs[i] += dt * vxs[i]; ys[i] += dt * vys[i]; zs[i] += dt * vzs[i];
    const S dx = xs[i] - x0[i], dy = ys[i] - y0[i], dz = zs[i] - z0[i];
    const S d2 = dx * dx + dy * dy + dz * dz;
    maxd2 = d2 > maxd2 ? d2 : maxd2;
  }
  return maxd2;
}

/// share[i] for particles [lo, hi): what each bridge of particle i receives from it, the term
/// V_i/N_i of Eq. 5 with the previous step's bridge count nb_prev (a new bridge counts itself:
/// N >= 1). `printed`: the printed convention, whose V_i is itself divided by N_i
/// (docs/theory.md erratum E2). Once per particle and step instead of twice per bridge.
template <class S>
void update_shares(const S* liq, const std::uint32_t* nb_prev, S* share, bool printed, std::ptrdiff_t lo,
                   std::ptrdiff_t hi) noexcept {
  for (std::ptrdiff_t i = lo; i < hi; ++i) {
    const S ni = S(std::max<std::uint32_t>(nb_prev[i], 1u));
    const S vi = printed ? liq[i] / ni : liq[i];
    share[i] = vi / ni;  // Eq. 5
  }
}

}  // namespace capillary::dem

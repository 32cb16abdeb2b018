// SPDX-License-Identifier: MIT
/// \file
/// \brief The energy of a liquid bridge: the work of a law's force over the gap, from the
///        current gap h to the rupture distance h_r, W(h) = integral_h^{h_r} F(s) ds.
///
/// W(h) is the work needed to pull the pair apart from h until the bridge breaks; as a
/// potential energy of the pair the bridge contributes U_cap(h) = -W(h) (then -dU_cap/dh = -F,
/// the attraction). U_cap is continuous at rupture (W(h_r) = 0) while the force jumps from
/// F(h_r) to 0, so an undamped pair with a bridge and an elastic contact conserves
/// kinetic + elastic + U_cap while the bridge holds (tests/dem/energy_oscillation.test.cpp).
/// A bridge that forms at contact (gap h_f <= 0, capillary::bridge) and ruptures at h_r has
/// taken W(h_f) out of the pair's mechanical energy over its life; nothing gives it back on
/// the next approach (no bridge before contact), so W(h_f) is the energy dissipated by one
/// formation-rupture cycle (docs/theory.md, "Bridge energy").
///
/// The integrand is the law's force() exactly as a DEM sees it, clamps included: below the
/// Eq. 4 minimum gap lambda R (laws::toroidal) and in overlap (every law: contact) the force is
/// constant and W grows linearly. The volume is held fixed along the path (the bridges of
/// capillary::dem keep their volume from formation to rupture).
///
/// How: a law that declares `work(g, f, V, h_end)` (laws/law_concept.hpp, has_work_v) gives the
/// closed form; every other law is integrated by adaptive Gauss-Kronrod (quadrature.hpp) in
/// double, with break points at contact and at the Eq. 4 clamp, to a relative tolerance of
/// 1e-10. Both are checked against each other and against an independent composite Simpson
/// integration (tests/laws/energy.test.cpp). Scalar policies only (raw<double>, raw<float>,
/// si<double>); the closed-form members also work on batches.
///
/// Errors: invalid geometry, fluid or volume throw capillary::invalid_argument (validate.hpp);
/// a quadrature that does not reach its tolerance (not seen for any law on its validity range)
/// throws std::runtime_error naming the law, the gap and the volume. Nothing returns NaN.
#pragma once

#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/laws/law_concept.hpp>
#include <capillary/quadrature.hpp>
#include <capillary/units.hpp>
#include <capillary/validate.hpp>

#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace capillary {

namespace bridge_energy_detail {

template <class U>
constexpr bool scalar_policy_v = std::is_same_v<typename U::scalar, typename U::element> &&
                                 std::is_floating_point_v<typename U::element>;

/// The inputs as raw<double> values.
template <class U>
pair_geometry<raw<double>> to_raw(const pair_geometry<U>& g) {
  return {double(si_value<U>(g.r1)), double(si_value<U>(g.r2)), double(si_value<U>(g.separation)), g.wall};
}
template <class U>
fluid<raw<double>> to_raw(const fluid<U>& f) {
  return {double(si_value<U>(f.surface_tension)), double(si_value<U>(f.contact_angle)),
          double(si_value<U>(f.viscosity)), double(si_value<U>(f.receding_contact_angle))};
}

/// Where the law's force has a kink: contact (every law) and the Eq. 4 clamp (laws with lambda;
/// both readings of the wall radius, a break point where there is no kink costs nothing).
template <class Law>
std::vector<double> kinks(const Law& law, const pair_geometry<raw<double>>& g) {
  std::vector<double> out{0.0};
  if constexpr (has_lambda_v<Law>) {
    out.push_back(law.lambda * harmonic_mean_radius(g));
    out.push_back(law.lambda * g.r1);
  } else {
    (void)law;
  }
  return out;
}

}  // namespace bridge_energy_detail

/// Work of law's force over the gap from g.separation to h_end by adaptive quadrature, whether
/// or not the law has a closed form (the reference the closed forms are tested against).
template <class Law, class U>
typename U::energy bridge_work_quadrature(const Law& law, const pair_geometry<U>& g, const fluid<U>& f,
                                          const typename U::volume& V, const typename U::length& h_end,
                                          double rel_tol = 1e-10) {
  static_assert(bridge_energy_detail::scalar_policy_v<U>, "bridge_work_quadrature: scalar policies only");
  static_assert(is_capillary_law_v<Law>, "bridge_work_quadrature: Law must satisfy laws/law_concept.hpp");
  validate(g, f, V);
  const double b = check::finite("h_end", double(si_value<U>(h_end)), "m");
  const auto gr = bridge_energy_detail::to_raw(g);
  const auto fr = bridge_energy_detail::to_raw(f);
  const double Vr = double(si_value<U>(V));
  auto force_at = [&](double s) {
    auto gs = gr;
    gs.separation = s;
    return law.force(gs, fr, Vr);
  };
  const quadrature::result r =
      quadrature::integrate(force_at, gr.separation, b, 0.0, rel_tol, 2000, bridge_energy_detail::kinks(law, gr));
  if (!r.converged) {
    std::ostringstream os;
    os.precision(12);
    os << "bridge energy of law " << Law::name << ": quadrature from gap " << gr.separation << " m to " << b
       << " m (volume " << Vr << " m^3) did not reach the relative tolerance " << rel_tol << " (error estimate "
       << r.abs_error << " J of " << r.value << " J)";
    throw std::runtime_error(os.str());
  }
  return U::template from_si<typename U::energy>(typename U::scalar(r.value));
}

/// Work of law's force over the gap from g.separation to h_end: the law's closed form
/// (has_work_v) if it has one, else bridge_work_quadrature().
template <class Law, class U>
typename U::energy bridge_work(const Law& law, const pair_geometry<U>& g, const fluid<U>& f,
                               const typename U::volume& V, const typename U::length& h_end) {
  static_assert(bridge_energy_detail::scalar_policy_v<U>, "bridge_work: scalar policies only");
  if constexpr (has_work_v<Law, U>) {
    validate(g, f, V);
    check::finite("h_end", double(si_value<U>(h_end)), "m");
    return law.work(g, f, V, h_end);
  } else {
    return bridge_work_quadrature(law, g, f, V, h_end);
  }
}

/// The bridge energy W(h) = integral_h^{h_r} F(s) ds at the geometry's gap h, with h_r the
/// rupture criterion's distance (the law's default criterion unless one is given); 0 at and
/// beyond h_r. Throws for invalid inputs (validate.hpp).
template <class Law, class U, class Crit = typename Law::default_rupture>
typename U::energy bridge_energy(const Law& law, const pair_geometry<U>& g, const fluid<U>& f,
                                 const typename U::volume& V, const Crit& rupture = Crit{}) {
  static_assert(bridge_energy_detail::scalar_policy_v<U>, "bridge_energy: scalar policies only");
  static_assert(is_rupture_criterion_v<Crit>, "bridge_energy: Crit must satisfy laws/law_concept.hpp");
  validate(g, f, V);
  const typename U::length h_r = rupture.distance(g, f, V);
  if (!(g.separation < h_r)) return U::template from_si<typename U::energy>(typename U::scalar(0));
  return bridge_work(law, g, f, V, h_r);
}

}  // namespace capillary

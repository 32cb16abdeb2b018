// SPDX-License-Identifier: MIT
/// \file
/// \brief Checks LIGGGHTS runs of the fix `capillary` against the library, called directly.
///
///   check two_spheres DUMP LAW GAMMA THETA_DEG W RHO_S RHO_W
///       Dump of the two-sphere pull (atoms 1 and 2, nothing else acting on them while
///       separated). The expected force is computed here from the dumped positions with the law
///       type of capillary::all_laws named LAW and its default rupture criterion, called directly
///       (not through the fix's run-time law table): V = V_1 + V_2 (Eq. 5, each sphere has only
///       this bridge, N = 1), V_i from Eq. 6 with RHO_S. The bridge exists from the first step
///       (contact) until the first step with gap > L_r(V), and is gone from then on. Tolerance
///       1e-12 relative: the fix evaluates the same double expressions, the dump prints 17 digits.
///   check sphere_wall DUMP LAW GAMMA THETA_DEG W RHO_S RHO_W plane|cylinder R
///       Dump of one sphere (atom 1) pulled off a wall with nothing else acting on it: the
///       plane z = 0 or the inner surface of the cylinder of radius R around the z axis. The
///       expected force is the law's sphere-plate kernel (pair_geometry::sphere_wall, the law
///       type called directly) at the dumped gap (z - r, or R - rho - r) with V = V_1 (the wall
///       carries no liquid, N = 1), towards the wall, from contact until the first step beyond
///       the law's rupture distance for that geometry, and 0 from then on (1e-12 relative).
///   check sphere_wall_conserved DUMP LAW GAMMA THETA_DEG W RHO_S RHO_W plane|cylinder R FMAX FMIN VZ DT
///       The same with `liquid conserved` (the dump has f_cap[1], f_cap[2]): the bridge has rule
///       W's volume, wall_draw(V_1, FMAX V_1) (liquid_conserved.hpp; closed form min(V_1, FMAX
///       V_1), 1e-15), its force the kernel at that volume; the sphere's free liquid is V_1 - V
///       while bridged and V_1 from the rupture on (1e-12 V_1), its bridge count 1, then 0.
///       VZ > 0: the cylinder acts only on its group, the beads at or above z = VZ t (t = step
///       DT, fix capillary/above): the bridge must end, and its liquid come back, at the first
///       step the sphere is below that edge, before the rupture distance (required once).
///   check moving_pair DUMP LAW GAMMA THETA_DEG W RHO_S RHO_W RECEDING_DEG ETA RATIO REQUIRE
///   check moving_wall DUMP LAW GAMMA THETA_DEG W RHO_S RHO_W RECEDING_DEG ETA RATIO plane|cylinder R VW REQUIRE
///       The same two spheres (or the sphere at the wall, as sphere_wall) in any motion given by
///       fix move, with hysteresis (RECEDING_DEG < THETA_DEG) and the viscous force (viscosity ETA,
///       minimum gap RATIO R*). Expected, from the dumped positions, velocities and angular
///       velocities: the relative velocity at the mid-gap point, written out here from its
///       definition, vc = (v_2 + w_2 x (x_c - x_2)) - (v_1 + w_1 x (x_c - x_1)), x_c = x_1 +
///       (r_1 + h/2) n (a wall: v_2 = VW, "vx,vy,vz", w_2 = 0), its normal part dh/dt = n.vc and
///       tangential part v_t;
///       the law type's force with the receding angle when dh/dt > 0, else with THETA_DEG; the
///       rupture criterion with the receding angle; plus viscous_bridge's normal force at dh/dt
///       and its tangential force along v_t (capillary/viscous.hpp, called directly), whose
///       torques are -(r_k + h/2) n x F_t on each sphere. Force and torque of each atom: 1e-12
///       of the vector's magnitude per component (the same double kernels; the mid-gap velocity
///       is summed in another order here, which moves the last bits of it only). REQUIRE is a
///       comma list of what the run must cover, so that the check cannot pass vacuously:
///       `rupture` (>= 10 steps after the rupture), `approach` (>= 10 bridged steps with
///       dh/dt < 0), `tangential` (>= 10 steps with a tangential force above 1 % of the
///       capillary one); always >= 10 stretched steps, and with hysteresis >= 10 steps where the
///       two angles' forces differ by more than 1 %, with a viscosity >= 10 steps where the
///       viscous normal force exceeds 1 % of the capillary one. Then the same once more through
///       capillary::dem itself: its add_bridge_force() (dem/interactions.hpp) with the law
///       bound to the two fluids and its bridge_model, fed the motion from dem/viscous_pair.hpp
///       (pair_motion, wall_motion) and its rupture criterion with the model's fluid, so the fix
///       is shown to follow the DEM's rule, not only this checker's reading of it (same 1e-12).
///   check same DUMP_A DUMP_B
///       Same steps, atoms, forces and torques (1e-12 relative): a 1-rank run against a 2-rank
///       run.
///   check same_bridges DUMP_A DUMP_B
///       The same packing run twice with different neighbour-list histories (e.g. rebuilt every
///       step against rebuilt only when needed, or on another number of ranks): at every step
///       every particle holds the same number of bridges (column f_cap, or f_cap[1] under liquid conserved, exactly) and sits at
///       the same place to 1e-15 m (1e-12 of the 1 mm radius: lists built at other steps sum the
///       contact forces in another order, which moves the last bits only). A bridge the fix
///       lost or kept wrongly across a rebuild changes a count.
///   check liquid DUMP PRINTFILE W RHO_S RHO_W
///       Liquid bookkeeping of a packing: with N_i(t) from the per-atom output (column f_cap),
///       the liquid in bridges the fix reports (PRINTFILE: "step bridges liquid" per line) must be
///       sum_i N_i(t) V_i / max(N_i(t-1), 1) (each bridge holds V_i/N_i + V_j/N_j, Eq. 5, with the
///       previous step's counts), and bridges = sum_i N_i / 2. Tolerance 1e-12 relative (sums of
///       a few hundred terms in a different order; printed with 15 digits).
///   check conserved_pair DUMP LAW GAMMA THETA_DEG W RHO_S RHO_W FMAX FMIN
///       The two-sphere pull with `liquid conserved` (bridge_max_fraction FMAX, bridge_min_fraction
///       FMIN; the dump has f_cap[1], the bridge count, and f_cap[2], the free liquid F_i). Each
///       sphere starts with its Eq. 6 liquid V_i (liquid_per_particle with RHO_S; checked
///       against m_i W / RHO_W from the dumped mass, 1e-14) and, touching the other only, offers
///       all of it (k_i = 1): the bridge formed at step 0 has rule F's draw, pair_draw(V_1, V_2,
///       FMAX (V_1 + V_2)) (include/capillary/dem/liquid_conserved.hpp, called here: the
///       library's rule, tag 1 as particle i, as the fix orders a pair), checked as well against
///       its closed form: V = min(V_1 + V_2, FMAX (V_1 + V_2)), atom k giving V V_k / (V_1 + V_2)
///       (1e-15 relative). While the bridge exists (until the first step with gap > L_r(V), the
///       law's own criterion at that V): F_k = V_k - (its draw), both counts 1, the force the
///       law's kernel at the dumped gap with that V; from the rupture on: no force, counts 0, and
///       F_k = V_k - draw_k + rule R's return, rupture_share_i(V, r_1, r_2) to atom 1 and the rest
///       to atom 2 (closed form V r_k / (r_1 + r_2)). Tolerances 1e-12 relative (of V_k for the
///       liquid: a draw and a return are a few roundings; of the force: the same double kernel).
///       The pull must have >= 10 stretched and >= 10 ruptured steps.
///   check conserved_liquid DUMP PRINTFILE W RHO_W
///       A packing with `liquid conserved` (dump: f_cap[1], f_cap[2] per atom; PRINTFILE: "step
///       bridges liquid_in_bridges free total" per line, fix print of f_cap[1], [2], [4], [5]).
///       At every printed step: total = sum_i m_i W / RHO_W of the dumped masses (the liquid the
///       water content puts in, w m_s / rho_w), to 1e-12 relative (the error bound of
///       docs/liquid-migration.md, (4 events + 2 n) eps V_total, is 1e-12 for a few thousand
///       events; the print has 15 digits); free = sum_i F_i of the dump (1e-12); free + in
///       bridges = total (1e-12); bridges = sum_i N_i / 2 (exact); no F_i below -1e-12 V_i.
///       Migration: at some step some particle with no bridge holds free liquid differing from
///       its V_i by more than 1 % of V_i (the liquid it started with: under eq5 nothing moves,
///       and a bridgeless particle would hold exactly V_i); the largest such change is printed.
/// Exit 0 when every check holds, 1 otherwise (with a FAIL line).
#include "dump_reader.hpp"

#include <capillary/bridge.hpp>
#include <capillary/constants.hpp>
#include <capillary/laws.hpp>
#include <capillary/liquid.hpp>
#include <capillary/bound_law.hpp>
#include <capillary/viscous.hpp>

#include <capillary/dem/interactions.hpp>
#include <capillary/dem/liquid_conserved.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

namespace {

using policy = capillary::raw<double>;
using geometry = capillary::pair_geometry<policy>;
using fluid = capillary::fluid<policy>;
using namespace liggghts_test;

int failures = 0;

bool close(double a, double b, double rel) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) <= rel * scale;
}

void expect_close(const std::string& what, double got, double want, double rel) {
  if (close(got, want, rel)) return;
  ++failures;
  if (failures <= 20)
    std::printf("FAIL %s: got %.17g, expected %.17g (relative difference %.3g, tolerance %.0e)\n", what.c_str(), got,
                want, std::abs(got - want) / std::max(std::abs(want), 1e-300), rel);
}

void expect(bool ok, const std::string& what) {
  if (ok) return;
  ++failures;
  std::printf("FAIL %s\n", what.c_str());
}

/// A double with all its digits.
std::string g17(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// Force and rupture distance of law `name` (the kernel types themselves, not the CLI table).
struct kernel {
  std::function<double(const geometry&, const fluid&, double)> force, rupture;
};

kernel kernel_named(const std::string& name) {
  kernel k;
  capillary::for_each_type(capillary::all_laws{}, [&](auto law) {
    using L = decltype(law);
    if (name != L::name) return;
    k.force = [law](const geometry& g, const fluid& f, double V) { return double(law.template force<policy>(g, f, V)); };
    const typename L::default_rupture crit{};  // the law's own criterion (laws/law_concept.hpp)
    k.rupture = [crit](const geometry& g, const fluid& f, double V) {
      return double(crit.template distance<policy>(g, f, V));
    };
  });
  if (!k.force || !k.rupture) {
    std::printf("FAIL unknown law %s\n", name.c_str());
    std::exit(1);
  }
  return k;
}

namespace dem = capillary::dem;

/// capillary::dem's bridge force (add_bridge_force) and rupture distance for law `name`, bound
/// as the DEM binds it (dem::advancing_fluid, dem::receding_fluid of the same liquid_params).
struct dem_bridge {
  std::function<void(const geometry&, double, const dem::v3<double>&, const dem::bridge_motion<double>&,
                     dem::v3<double>&, dem::v3<double>&, dem::v3<double>&)>
      force;
  std::function<double(const geometry&, double)> rupture;
};

dem_bridge dem_named(const std::string& name, const dem::liquid_params& l) {
  dem_bridge d;
  capillary::for_each_type(capillary::all_laws{}, [&](auto law) {
    using L = decltype(law);
    if (name != L::name) return;
    using kernel_t = capillary::bound_law<L, policy>;
    using crit_t = typename L::default_rupture;
    const kernel_t advancing = capillary::bind(law, dem::advancing_fluid<double>(l));
    const kernel_t receding = capillary::bind(law, dem::receding_fluid<double>(l));
    const fluid fl = dem::receding_fluid<double>(l);
    capillary::viscous_bridge visc;
    visc.min_gap_ratio = l.viscous_min_gap_ratio;
    const bool hysteresis = dem::has_hysteresis(l), viscous = l.viscosity > 0;
    d.force = [=](const geometry& g, double V, const dem::v3<double>& n, const dem::bridge_motion<double>& m,
                  dem::v3<double>& f2, dem::v3<double>& t1, dem::v3<double>& t2) {
      const crit_t crit{};
      const dem::bridge_model<double, kernel_t, crit_t> liq{advancing, crit, fl, true, false, 0.0, 0.0,
                                                            receding, hysteresis, viscous, visc};
      dem::add_bridge_force(liq, g, V, n, [&] { return m; }, f2, t1, t2);
    };
    d.rupture = [fl](const geometry& g, double V) { return double(crit_t{}.template distance<policy>(g, fl, V)); };
  });
  if (!d.force) {
    std::printf("FAIL unknown law %s\n", name.c_str());
    std::exit(1);
  }
  return d;
}

int two_spheres(char** a) {
  const auto frames = read_dump(a[0]);
  const kernel k = kernel_named(a[1]);
  const fluid fl{std::atof(a[2]), std::atof(a[3]) * capillary::constants<double>::deg};
  const double w = std::atof(a[4]), rho_s = std::atof(a[5]), rho_w = std::atof(a[6]);
  capillary::bridge<policy> b;
  int bridged_separated = 0, after_rupture = 0;
  for (const frame& f : frames) {
    const double dx = f.at(2, "x") - f.at(1, "x"), dy = f.at(2, "y") - f.at(1, "y"), dz = f.at(2, "z") - f.at(1, "z");
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double r1 = f.at(1, "radius"), r2 = f.at(2, "radius");
    const double gap = dist - (r1 + r2);
    const geometry g = geometry::spheres(r1, r2, gap);
    // Eq. 6 (corrected reading) and Eq. 5 with N = 1 on both sides
    const double V = capillary::liquid_per_particle<policy>(r1, w, rho_s, rho_w) +
                     capillary::liquid_per_particle<policy>(r2, w, rho_s, rho_w);
    b.set_volume(V);
    b.update(gap, gap > 0 ? k.rupture(g, fl, V) : 0.0);
    const double F = b.exists() ? k.force(g, fl, V) : 0.0;
    if (b.exists() && gap > 0) ++bridged_separated;
    if (!b.exists()) ++after_rupture;
    const std::string at = "step " + std::to_string(f.step) + " (gap " + std::to_string(gap) + " m)";
    // attractive: atom 1 pulled along +d, atom 2 along -d
    for (const char* c : {"x", "y", "z"}) {
      const double e = (c[0] == 'x' ? dx : c[0] == 'y' ? dy : dz) / dist;
      const std::string col = std::string("f") + c;
      if (F == 0.0) {
        expect(f.at(1, col) == 0.0 && f.at(2, col) == 0.0, at + ": " + col + " not zero after the rupture");
      } else {
        expect_close(at + ": atom 1 " + col, f.at(1, col), F * e, 1e-12);
        expect_close(at + ": atom 2 " + col, f.at(2, col), -F * e, 1e-12);
      }
    }
  }
  // the pull must cover both regimes, or the test would pass vacuously
  expect(bridged_separated >= 10, "fewer than 10 steps with a stretched bridge: " + std::to_string(bridged_separated));
  expect(after_rupture >= 10, "fewer than 10 steps after the rupture: " + std::to_string(after_rupture));
  std::printf("%zu steps, %d with a stretched bridge, %d after the rupture, %d failures\n", frames.size(),
              bridged_separated, after_rupture, failures);
  return failures ? 1 : 0;
}

int sphere_wall(char** a, bool conserved) {
  namespace dem = capillary::dem;
  const auto frames = read_dump(a[0]);
  const kernel k = kernel_named(a[1]);
  const fluid fl{std::atof(a[2]), std::atof(a[3]) * capillary::constants<double>::deg};
  const double w = std::atof(a[4]), rho_s = std::atof(a[5]), rho_w = std::atof(a[6]);
  const bool cylinder = std::string(a[7]) == "cylinder";
  const double R = std::atof(a[8]);
  // conserved (rule W): the bridge takes the sphere's offer, all its liquid V_1 (k = 1), up to
  // f_max V_1 (the library's wall_draw), and gives all of it back at the rupture
  const double f_max = conserved ? std::atof(a[9]) : 1.0;
  // the cylinder's group left at z < VZ t (fix capillary/above's edge, the same expression)
  const double release = conserved ? std::atof(a[11]) : 0.0, dt = conserved ? std::atof(a[12]) : 0.0;
  capillary::bridge<policy> b;
  int bridged_separated = 0, after_rupture = 0, released = 0;
  for (const frame& f : frames) {
    const double x = f.at(1, "x"), y = f.at(1, "y"), z = f.at(1, "z"), r = f.at(1, "radius");
    const double V1 = capillary::liquid_per_particle<policy>(r, w, rho_s, rho_w);  // Eq. 6
    double gap = 0, n[3] = {0, 0, -1};  // unit vector from the sphere towards the wall
    if (cylinder) {
      const double rho = std::sqrt(x * x + y * y);
      gap = R - rho - r;
      n[0] = x / rho;
      n[1] = y / rho;
      n[2] = 0;
    } else {
      gap = z - r;
    }
    const geometry g = geometry::sphere_wall(r, gap);
    // Eq. 5 with N = 1 and a wall without liquid: V_1; conserved: rule W
    const double V = conserved ? dem::wall_draw(V1, dem::bridge_volume_bound(f_max, V1, 0.0)).volume : V1;
    if (conserved) {
      expect_close("rule W volume against min(V_1, f_max V_1)", V, std::min(V1, f_max * V1), 1e-15);
      expect(V >= std::atof(a[10]) * V1, "the wall bridge would not form (V below f_min V_1)");
    }
    b.set_volume(V);
    const bool in_group = !(release > 0) || z >= 0.0 + release * double(f.step) * dt;
    if (!in_group && b.exists()) {
      // out of the cylinder's group: rule W, the bridge gives its liquid back (here before L_r)
      expect(gap <= k.rupture(g, fl, V), "the release came after the rupture distance: nothing tested");
      ++released;
    }
    if (!in_group) b = capillary::bridge<policy>{};
    b.update(gap, gap > 0 ? k.rupture(g, fl, V) : 0.0);
    if (!in_group) b = capillary::bridge<policy>{};
    const double F = b.exists() ? k.force(g, fl, V) : 0.0;
    if (b.exists() && gap > 0) ++bridged_separated;
    if (!b.exists()) ++after_rupture;
    const std::string at = "step " + std::to_string(f.step) + " (gap " + std::to_string(gap) + " m)";
    if (conserved) {
      // free liquid V_1 - V while bridged, all of V_1 back after the rupture (1e-12 V_1)
      const double F1 = b.exists() ? V1 - V : V1, got = f.at(1, "f_cap[2]");
      expect(std::abs(got - F1) <= 1e-12 * V1, at + ": free liquid " + g17(got) + " m^3, expected " + g17(F1));
      expect(f.at(1, "f_cap[1]") == (b.exists() ? 1.0 : 0.0), at + ": bridge count");
    }
    for (int c = 0; c < 3; ++c) {
      const std::string col = std::string("f") + char('x' + c);
      if (F == 0.0 || n[c] == 0.0)
        expect(f.at(1, col) == 0.0, at + ": " + col + " not zero");
      else
        expect_close(at + ": " + col, f.at(1, col), F * n[c], 1e-12);
    }
  }
  expect(bridged_separated >= 10, "fewer than 10 steps with a stretched bridge: " + std::to_string(bridged_separated));
  expect(after_rupture >= 10, "fewer than 10 steps after the rupture: " + std::to_string(after_rupture));
  if (release > 0) expect(released == 1, "the sphere did not leave the cylinder's group while bridged");
  std::printf("%zu steps, %d with a stretched bridge, %d after the rupture%s, %d failures\n", frames.size(),
              bridged_separated, after_rupture, released ? " (released: out of the cylinder's group)" : "",
              failures);
  return failures ? 1 : 0;
}

/// A 3-vector of the checker (its own arithmetic, not capillary::dem's v3).
struct vec {
  double c[3] = {0, 0, 0};
  double operator[](int k) const { return c[k]; }
  friend vec operator+(vec a, const vec& b) { for (int k = 0; k < 3; ++k) a.c[k] += b.c[k]; return a; }
  friend vec operator-(vec a, const vec& b) { for (int k = 0; k < 3; ++k) a.c[k] -= b.c[k]; return a; }
  friend vec operator*(double s, vec a) { for (double& x : a.c) x *= s; return a; }
  friend double dot(const vec& a, const vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  friend vec cross(const vec& a, const vec& b) {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }
  double norm() const { return std::sqrt(dot(*this, *this)); }
};

dem::v3<double> to_v3(const vec& a) { return {a[0], a[1], a[2]}; }
vec from_v3(const dem::v3<double>& a) { return {{a.x, a.y, a.z}}; }

vec column(const frame& f, long id, const char* x, const char* y, const char* z) {
  return {{f.at(id, x), f.at(id, y), f.at(id, z)}};
}

/// Component-wise comparison of two vectors to `rel` of the expected vector's magnitude.
void expect_vec(const std::string& what, const vec& got, const vec& want, double rel) {
  const double scale = std::max(want.norm(), got.norm());
  for (int k = 0; k < 3; ++k) {
    if (std::abs(got[k] - want[k]) <= rel * scale) continue;
    ++failures;
    if (failures <= 20)
      std::printf("FAIL %s[%d]: got %.17g, expected %.17g (difference %.3g of |F|, tolerance %.0e)\n", what.c_str(),
                  k, got[k], want[k], std::abs(got[k] - want[k]) / std::max(scale, 1e-300), rel);
  }
}

/// moving_pair / moving_wall: see the comment at the top.
int moving(char** a, bool wall) {
  const auto frames = read_dump(a[0]);
  const kernel k = kernel_named(a[1]);
  const double deg = capillary::constants<double>::deg;
  const double gamma = std::atof(a[2]), theta = std::atof(a[3]), receding = std::atof(a[7]);
  const fluid advancing{gamma, theta * deg};
  fluid stretched{gamma, receding * deg};
  stretched.viscosity = std::atof(a[8]);
  const bool hysteresis = receding != theta;
  capillary::viscous_bridge visc;
  visc.min_gap_ratio = std::atof(a[9]);
  const double w = std::atof(a[4]), rho_s = std::atof(a[5]), rho_w = std::atof(a[6]);
  const bool cylinder = wall && std::string(a[10]) == "cylinder";
  const double R = wall ? std::atof(a[11]) : 0.0;
  const std::string require = a[wall ? 13 : 10];
  vec wall_velocity;
  if (wall && std::sscanf(a[12], "%lf,%lf,%lf", &wall_velocity.c[0], &wall_velocity.c[1], &wall_velocity.c[2]) != 3) {
    std::printf("FAIL VW = '%s': expected vx,vy,vz\n", a[12]);
    return 1;
  }
  dem::liquid_params liquid;  // the same liquid as capillary::dem takes it
  liquid.surface_tension = gamma;
  liquid.contact_angle = theta * deg;
  liquid.receding_contact_angle = hysteresis ? receding * deg : dem::liquid_params::same_angle;
  liquid.viscosity = stretched.viscosity;
  liquid.viscous_min_gap_ratio = visc.min_gap_ratio;
  const dem_bridge dem_model = dem_named(a[1], liquid);
  capillary::bridge<policy> b, b_dem;
  int stretched_steps = 0, approach = 0, after_rupture = 0, distinct = 0, viscous = 0, tangential = 0;
  double least_difference = std::numeric_limits<double>::infinity();  // of the two angles' forces
  for (const frame& f : frames) {
    const vec x1 = column(f, 1, "x", "y", "z"), v1 = column(f, 1, "vx", "vy", "vz");
    const vec w1 = column(f, 1, "omegax", "omegay", "omegaz");
    const double r1 = f.at(1, "radius");
    vec x2, v2, w2, n;  // body 2: atom 2, or the wall (at rest); n from body 1 to body 2
    double r2 = 0, gap = 0;
    if (!wall) {
      x2 = column(f, 2, "x", "y", "z");
      v2 = column(f, 2, "vx", "vy", "vz");
      w2 = column(f, 2, "omegax", "omegay", "omegaz");
      r2 = f.at(2, "radius");
      const double dist = (x2 - x1).norm();
      n = (1.0 / dist) * (x2 - x1);
      gap = dist - r1 - r2;
    } else if (cylinder) {
      const double rho = std::sqrt(x1[0] * x1[0] + x1[1] * x1[1]);
      n = {{x1[0] / rho, x1[1] / rho, 0.0}};
      gap = R - rho - r1;
    } else {
      n = {{0.0, 0.0, -1.0}};
      gap = x1[2] - r1;
    }
    const geometry g = wall ? geometry::sphere_wall(r1, gap) : geometry::spheres(r1, r2, gap);
    // Eq. 6 and Eq. 5 with N = 1 (a wall carries no liquid)
    const double V = capillary::liquid_per_particle<policy>(r1, w, rho_s, rho_w) +
                     (wall ? 0.0 : capillary::liquid_per_particle<policy>(r2, w, rho_s, rho_w));
    b.set_volume(V);
    b.update(gap, gap > 0 ? k.rupture(g, stretched, V) : 0.0);
    b_dem.set_volume(V);
    b_dem.update(gap, gap > 0 ? dem_model.rupture(g, V) : 0.0);
    // the relative velocity of 2 w.r.t. 1 at the mid-gap point x_c
    const vec xc = x1 + (r1 + 0.5 * gap) * n;
    const vec vc =
        wall ? wall_velocity - (v1 + cross(w1, xc - x1)) : (v2 + cross(w2, xc - x2)) - (v1 + cross(w1, xc - x1));
    const double rate = dot(vc, n);
    const vec vt = vc - rate * n;
    vec f2, t1, t2;  // force on body 2, torques on 1 and 2
    if (b.exists()) {
      const double Fa = k.force(g, advancing, V), Fr = k.force(g, stretched, V);
      const double F = hysteresis && rate > 0 ? Fr : Fa;
      f2 = vec{} - F * n;  // attractive
      const double fn = visc.normal_force(g, stretched, V, rate);
      const vec ft = visc.tangential_force(g, stretched, V, 1.0) * vt;
      f2 = f2 + fn * n + ft;
      t1 = vec{} - (r1 + 0.5 * gap) * cross(n, ft);
      t2 = vec{} - (r2 + 0.5 * gap) * cross(n, ft);
      if (gap > 0 && rate > 0) ++stretched_steps;
      if (rate < 0) ++approach;
      if (std::abs(Fa - Fr) > 0.01 * std::max(Fa, Fr)) ++distinct;
      least_difference = std::min(least_difference, std::abs(Fa - Fr) / std::max(Fa, Fr));
      if (std::abs(fn) > 0.01 * F) ++viscous;
      if (ft.norm() > 0.01 * F) ++tangential;
    } else {
      ++after_rupture;
    }
    const std::string at = "step " + std::to_string(f.step) + " (gap " + std::to_string(gap) + " m)";
    if (!b.exists()) {
      expect(!b_dem.exists(), at + ": capillary::dem's rupture criterion keeps a bridge here");
      for (const char* c : {"fx", "fy", "fz", "tqx", "tqy", "tqz"}) {
        expect(f.at(1, c) == 0.0, at + ": atom 1 " + c + " not zero without a bridge");
        if (!wall) expect(f.at(2, c) == 0.0, at + ": atom 2 " + c + " not zero without a bridge");
      }
      continue;
    }
    expect_vec(at + ": atom 1 force", column(f, 1, "fx", "fy", "fz"), vec{} - f2, 1e-12);
    expect_vec(at + ": atom 1 torque", column(f, 1, "tqx", "tqy", "tqz"), t1, 1e-12);
    if (!wall) {
      expect_vec(at + ": atom 2 force", column(f, 2, "fx", "fy", "fz"), f2, 1e-12);
      expect_vec(at + ": atom 2 torque", column(f, 2, "tqx", "tqy", "tqz"), t2, 1e-12);
    }
    // capillary::dem's own kernel on the same state
    expect(b_dem.exists(), at + ": capillary::dem's rupture criterion has no bridge here");
    const dem::v3<double> n3 = to_v3(n);
    const dem::bridge_motion<double> m =
        wall ? dem::wall_motion(to_v3(v1), to_v3(w1), r1, to_v3(wall_velocity), n3, gap)
             : dem::pair_motion(to_v3(v1), to_v3(w1), r1, to_v3(v2), to_v3(w2), r2, n3, gap);
    dem::v3<double> d2{0, 0, 0}, d1t{0, 0, 0}, d2t{0, 0, 0};
    dem_model.force(g, V, n3, m, d2, d1t, d2t);
    expect_vec(at + ": atom 1 force (capillary::dem)", column(f, 1, "fx", "fy", "fz"), vec{} - from_v3(d2), 1e-12);
    expect_vec(at + ": atom 1 torque (capillary::dem)", column(f, 1, "tqx", "tqy", "tqz"), from_v3(d1t), 1e-12);
    if (!wall) {
      expect_vec(at + ": atom 2 force (capillary::dem)", column(f, 2, "fx", "fy", "fz"), from_v3(d2), 1e-12);
      expect_vec(at + ": atom 2 torque (capillary::dem)", column(f, 2, "tqx", "tqy", "tqz"), from_v3(d2t), 1e-12);
    }
  }
  const auto needs = [&](const char* what) { return require.find(what) != std::string::npos; };
  expect(stretched_steps >= 10, "fewer than 10 steps with a stretched bridge: " + std::to_string(stretched_steps));
  if (needs("rupture"))
    expect(after_rupture >= 10, "fewer than 10 steps after the rupture: " + std::to_string(after_rupture));
  if (needs("approach")) expect(approach >= 10, "fewer than 10 bridged steps approaching: " + std::to_string(approach));
  if (needs("tangential"))
    expect(tangential >= 10, "fewer than 10 steps with a tangential force: " + std::to_string(tangential));
  if (hysteresis)
    expect(distinct >= 10, "fewer than 10 steps where the two angles' forces differ: " + std::to_string(distinct));
  if (stretched.viscosity > 0)
    expect(viscous >= 10, "fewer than 10 steps with a viscous normal force: " + std::to_string(viscous));
  std::printf("%zu steps, %d stretched, %d approaching, %d after the rupture, %d with distinct angles' forces, %d "
              "with a viscous normal force, %d with a tangential one (the angles' forces differ by >= %.3g), %d "
              "failures\n",
              frames.size(), stretched_steps, approach, after_rupture, distinct, viscous, tangential, least_difference,
              failures);
  return failures ? 1 : 0;
}

/// conserved_pair: see the comment at the top.
int conserved_pair(char** a) {
  namespace dem = capillary::dem;
  const auto frames = read_dump(a[0]);
  const kernel k = kernel_named(a[1]);
  const fluid fl{std::atof(a[2]), std::atof(a[3]) * capillary::constants<double>::deg};
  const double w = std::atof(a[4]), rho_s = std::atof(a[5]), rho_w = std::atof(a[6]);
  const double f_max = std::atof(a[7]), f_min = std::atof(a[8]);
  if (frames.empty()) {
    std::printf("FAIL empty dump\n");
    return 1;
  }
  const frame& f0 = frames.front();
  const double r1 = f0.at(1, "radius"), r2 = f0.at(2, "radius");
  // Eq. 6 (corrected reading) from the input's rho_s, and w m_i / rho_w from the dumped mass
  const double V1 = capillary::liquid_per_particle<policy>(r1, w, rho_s, rho_w);
  const double V2 = capillary::liquid_per_particle<policy>(r2, w, rho_s, rho_w);
  expect_close("V_1 against m_1 w / rho_w", V1, f0.at(1, "mass") * w / rho_w, 1e-14);
  expect_close("V_2 against m_2 w / rho_w", V2, f0.at(2, "mass") * w / rho_w, 1e-14);
  // rule F with k = 1 on both sides: each offers all its liquid
  const dem::bridge_draw<double> d = dem::pair_draw(V1, V2, dem::bridge_volume_bound(f_max, V1, V2));
  const double V = d.volume;
  // its closed form, written out here
  const double V_closed = std::min(V1 + V2, f_max * (V1 + V2));
  expect_close("rule F volume against min(V_1 + V_2, f_max (V_1 + V_2))", V, V_closed, 1e-15);
  expect_close("rule F draw from atom 1 against V V_1 / (V_1 + V_2)", d.from_i, V_closed * V1 / (V1 + V2), 1e-15);
  expect_close("rule F draw from atom 2 against V V_2 / (V_1 + V_2)", d.from_j, V_closed * V2 / (V1 + V2), 1e-15);
  expect(V > 0 && V >= f_min * (V1 + V2), "the bridge would not form (V below f_min (V_1 + V_2))");
  // rule R
  const double back1 = dem::rupture_share_i(V, r1, r2), back2 = V - back1;
  expect_close("rule R share of atom 1 against V r_1 / (r_1 + r_2)", back1, V * r1 / (r1 + r2), 1e-15);
  capillary::bridge<policy> b(V, false);
  int bridged_separated = 0, after_rupture = 0;
  for (const frame& f : frames) {
    const double dx = f.at(2, "x") - f.at(1, "x"), dy = f.at(2, "y") - f.at(1, "y"), dz = f.at(2, "z") - f.at(1, "z");
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double gap = dist - (r1 + r2);
    const geometry g = geometry::spheres(r1, r2, gap);
    b.update(gap, gap > 0 ? k.rupture(g, fl, V) : 0.0);
    const std::string at = "step " + std::to_string(f.step) + " (gap " + std::to_string(gap) + " m)";
    if (f.step == f0.step) expect(b.exists(), at + ": the spheres do not touch at the start");
    const double F = b.exists() ? k.force(g, fl, V) : 0.0;
    if (b.exists() && gap > 0) ++bridged_separated;
    if (!b.exists()) ++after_rupture;
    const double n_expected = b.exists() ? 1.0 : 0.0;
    expect(f.at(1, "f_cap[1]") == n_expected && f.at(2, "f_cap[1]") == n_expected, at + ": bridge counts");
    const double F1 = b.exists() ? V1 - d.from_i : V1 - d.from_i + back1;
    const double F2 = b.exists() ? V2 - d.from_j : V2 - d.from_j + back2;
    // to 1e-12 of the particle's V_i (F_k may be 0)
    const double got1 = f.at(1, "f_cap[2]"), got2 = f.at(2, "f_cap[2]");
    expect(std::abs(got1 - F1) <= 1e-12 * V1,
           at + ": free liquid of atom 1 " + g17(got1) + " m^3, expected " + g17(F1) + " (to 1e-12 V_1)");
    expect(std::abs(got2 - F2) <= 1e-12 * V2,
           at + ": free liquid of atom 2 " + g17(got2) + " m^3, expected " + g17(F2) + " (to 1e-12 V_2)");
    for (const char* c : {"x", "y", "z"}) {
      const double e = (c[0] == 'x' ? dx : c[0] == 'y' ? dy : dz) / dist;
      const std::string col = std::string("f") + c;
      if (F == 0.0) {
        expect(f.at(1, col) == 0.0 && f.at(2, col) == 0.0, at + ": " + col + " not zero without a bridge");
      } else {
        expect_close(at + ": atom 1 " + col, f.at(1, col), F * e, 1e-12);
        expect_close(at + ": atom 2 " + col, f.at(2, col), -F * e, 1e-12);
      }
    }
  }
  expect(bridged_separated >= 10, "fewer than 10 steps with a stretched bridge: " + std::to_string(bridged_separated));
  expect(after_rupture >= 10, "fewer than 10 steps after the rupture: " + std::to_string(after_rupture));
  std::printf("V_1 = %.6g, V_2 = %.6g m^3; bridge V = %.6g m^3 (%.4g of V_1 + V_2), drawn %.6g + %.6g, returned %.6g + "
              "%.6g; %zu steps, %d with a stretched bridge, %d after the rupture, %d failures\n",
              V1, V2, V, V / (V1 + V2), d.from_i, d.from_j, back1, back2, frames.size(), bridged_separated,
              after_rupture, failures);
  return failures ? 1 : 0;
}

/// conserved_liquid: see the comment at the top.
int conserved_liquid(char** a) {
  const auto frames = read_dump(a[0]);
  struct row {
    double bridges, in_bridges, free, total;
  };
  std::map<long, row> printed;
  {
    std::ifstream in(a[1]);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;  // fix print's header line
      std::istringstream r(line);
      long step = 0;
      row v{};
      if (r >> step >> v.bridges >> v.in_bridges >> v.free >> v.total) printed[step] = v;
    }
  }
  const double w = std::atof(a[2]), rho_w = std::atof(a[3]);
  if (frames.empty()) {
    std::printf("FAIL empty dump\n");
    return 1;
  }
  std::map<long, double> start;  // V_i = m_i w / rho_w
  double initial = 0;
  for (const auto& [id, r] : frames.front().atoms) initial += start[id] = r.at("mass") * w / rho_w;
  std::size_t checked = 0;
  int changed = 0;
  double moved = 0;  // the largest |F_i - V_i| / V_i of a particle without a bridge
  long moved_id = 0, moved_step = 0;
  for (std::size_t t = 0; t < frames.size(); ++t) {
    const frame& f = frames[t];
    const std::string at = "step " + std::to_string(f.step);
    double free = 0, count = 0;
    for (const auto& [id, r] : f.atoms) {
      const double Fi = r.at("f_cap[2]"), Ni = r.at("f_cap[1]"), Vi = start.at(id);
      free += Fi;
      count += Ni;
      expect(Fi >= -1e-12 * Vi, at + ": atom " + std::to_string(id) + " has negative free liquid");
      if (t > 0 && Ni != frames[t - 1].at(id, "f_cap[1]")) ++changed;
      if (Ni == 0 && std::abs(Fi - Vi) / Vi > moved) {
        moved = std::abs(Fi - Vi) / Vi;
        moved_id = id;
        moved_step = f.step;
      }
    }
    const auto p = printed.find(f.step);
    if (p == printed.end()) continue;
    expect_close(at + ": total liquid against sum m_i w / rho_w", p->second.total, initial, 1e-12);
    expect_close(at + ": free liquid against the dump's sum F_i", p->second.free, free, 1e-12);
    expect_close(at + ": free + in bridges against total", p->second.free + p->second.in_bridges, p->second.total,
                 1e-12);
    expect(p->second.bridges == count / 2, at + ": bridges " + std::to_string(p->second.bridges) +
                                               " != sum N_i / 2 = " + std::to_string(count / 2));
    ++checked;
  }
  expect(checked >= 10, "fewer than 10 steps checked");
  expect(changed > 0, "no bridge count changed during the run (formation and rupture were not exercised)");
  expect(moved > 0.01, "no particle without a bridge holds liquid 1 % away from its V_i (no migration seen): " +
                           std::to_string(moved));
  std::printf("%zu steps checked, total %.15g m^3, %d count changes, largest migration %.3g of V_i (atom %ld, step "
              "%ld, no bridge), %d failures\n",
              checked, initial, changed, moved, moved_id, moved_step, failures);
  return failures ? 1 : 0;
}

int same(char** a) {
  const auto fa = read_dump(a[0]), fb = read_dump(a[1]);
  expect(fa.size() == fb.size(), "different numbers of frames");
  std::size_t compared = 0;
  for (std::size_t t = 0; t < std::min(fa.size(), fb.size()); ++t) {
    expect(fa[t].step == fb[t].step, "different steps");
    for (const auto& [id, row] : fa[t].atoms)
      for (const char* c : {"fx", "fy", "fz", "tqx", "tqy", "tqz"}) {
        if (!row.count(c)) continue;  // a dump without torques
        const double x = row.at(c), y = fb[t].at(id, c);
        if (x == y) { ++compared; continue; }
        expect_close("step " + std::to_string(fa[t].step) + " atom " + std::to_string(id) + " " + c, x, y, 1e-12);
        ++compared;
      }
  }
  std::printf("%zu force and torque components compared, %d failures\n", compared, failures);
  return failures ? 1 : 0;
}

int same_bridges(char** a) {
  const auto fa = read_dump(a[0]), fb = read_dump(a[1]);
  expect(fa.size() == fb.size(), "different numbers of frames");
  std::size_t compared = 0;
  int changed = 0;
  for (std::size_t t = 0; t < std::min(fa.size(), fb.size()); ++t) {
    expect(fa[t].step == fb[t].step, "different steps");
    expect(fa[t].atoms.size() == fb[t].atoms.size(), "different numbers of atoms");
    for (const auto& [id, row] : fa[t].atoms) {
      const std::string at = "step " + std::to_string(fa[t].step) + " atom " + std::to_string(id);
      // the bridge count: f_cap (eq5's per-atom vector) or f_cap[1] (conserved's array)
      const std::string n = row.count("f_cap") ? "f_cap" : "f_cap[1]";
      const double na = row.at(n), nb = fb[t].at(id, n);
      expect(na == nb, at + ": bridges " + std::to_string(na) + " != " + std::to_string(nb));
      if (t > 0 && na != fa[t - 1].at(id, n)) ++changed;
      for (const char* c : {"x", "y", "z"})
        expect(std::abs(row.at(c) - fb[t].at(id, c)) <= 1e-15, at + ": " + c + " differs by more than 1e-15 m");
      ++compared;
    }
  }
  expect(changed > 0, "no bridge count changed during the run (formation and rupture were not exercised)");
  std::printf("%zu particle-steps compared, %d count changes, %d failures\n", compared, changed, failures);
  return failures ? 1 : 0;
}

int liquid(char** a) {
  const auto frames = read_dump(a[0]);
  std::map<long, std::pair<double, double>> printed;  // step -> (bridges, liquid)
  {
    std::ifstream in(a[1]);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;  // fix print's header line
      std::istringstream row(line);
      long step = 0;
      double n = 0, v = 0;
      if (row >> step >> n >> v) printed[step] = {n, v};
    }
  }
  const double w = std::atof(a[2]), rho_s = std::atof(a[3]), rho_w = std::atof(a[4]);
  std::size_t checked = 0;
  int changed = 0;
  for (std::size_t t = 1; t < frames.size(); ++t) {
    const frame &prev = frames[t - 1], &now = frames[t];
    expect(now.step == prev.step + 1, "dump every step needed");
    const auto p = printed.find(now.step);
    if (p == printed.end()) continue;
    double expected = 0, count = 0;
    for (const auto& [id, row] : now.atoms) {
      const double Vi = capillary::liquid_per_particle<policy>(row.at("radius"), w, rho_s, rho_w);
      const double n_now = row.at("f_cap"), n_prev = prev.at(id, "f_cap");
      if (n_now != n_prev) ++changed;
      expected += n_now * Vi / std::max(n_prev, 1.0);  // Eq. 5 summed over i's bridges
      count += n_now;
    }
    expect(p->second.first == count / 2, "step " + std::to_string(now.step) + ": bridges " +
                                             std::to_string(p->second.first) + " != sum N_i / 2 = " +
                                             std::to_string(count / 2));
    expect_close("step " + std::to_string(now.step) + ": liquid in bridges", p->second.second, expected, 1e-12);
    ++checked;
  }
  expect(checked >= 10, "fewer than 10 steps checked");
  expect(changed > 0, "no bridge count changed during the run (the bookkeeping under change was not exercised)");
  std::printf("%zu steps checked, %d count changes, %d failures\n", checked, changed, failures);
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "two_spheres" && argc == 9) return two_spheres(argv + 2);
    if (mode == "sphere_wall" && argc == 11) return sphere_wall(argv + 2, false);
    if (mode == "sphere_wall_conserved" && argc == 15) return sphere_wall(argv + 2, true);
    if (mode == "moving_pair" && argc == 13) return moving(argv + 2, false);
    if (mode == "moving_wall" && argc == 16) return moving(argv + 2, true);
    if (mode == "same" && argc == 4) return same(argv + 2);
    if (mode == "liquid" && argc == 7) return liquid(argv + 2);
    if (mode == "same_bridges" && argc == 4) return same_bridges(argv + 2);
    if (mode == "conserved_pair" && argc == 11) return conserved_pair(argv + 2);
    if (mode == "conserved_liquid" && argc == 6) return conserved_liquid(argv + 2);
  } catch (const std::exception& e) {
    std::printf("FAIL %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: see the comment at the top of check.cpp\n");
  return 2;
}

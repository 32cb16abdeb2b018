// The force pass evaluates its pairs' contacts in packs (dem/pair_batch.hpp, lanes of
// dem/lanes.hpp) and finishes each pair with finish_pair(); the scalar pair_force() is the
// reference. Both must give the same bits, lane by lane, for every kind of pair: touching
// (with zero, tilted or sliding history, so that the rotation's and the limits' selects take
// either side), apart but bridged (held or ruptured), apart without a bridge, just separated,
// and for every list length (a last pack padded with copies of the last pair). The expected
// values are pair_force()'s, an independent evaluation (scalar branches, no packs); the lane
// operations themselves are checked against the scalar ones, including infinities and NaNs.
// With Eq. 5 bridges (no hysteresis, no viscosity) the bridge force magnitudes are packed too
// (dem/packed_bridge.hpp); finish_pair() must then give the same bits with them.
#include <capillary/bound_law.hpp>
#include <capillary/dem/interactions.hpp>
#include <capillary/dem/lanes.hpp>
#include <capillary/dem/packed_bridge.hpp>
#include <capillary/dem/pair_batch.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>

#include "support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace pair_batch_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace {
namespace dem = capillary::dem;
using demtest::uniform;
using law = capillary::bound_law<capillary::laws::toroidal, capillary::raw<double>>;
using model = dem::bridge_model<double, law, capillary::laws::lian_rupture>;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
bool same(double a, double b) { return bits(a) == bits(b); }
bool same(const dem::v3<double>& a, const dem::v3<double>& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }
bool same(const dem::pair_state<double>& a, const dem::pair_state<double>& b) {
  return same(a.c.fs, b.c.fs) && same(a.c.mr, b.c.mr) && same(a.volume, b.volume) && a.bridged == b.bridged &&
         a.touching == b.touching && a.slip == b.slip && a.event == b.event;
}
bool same(const dem::pair_result<double>& a, const dem::pair_result<double>& b) {
  return same(a.f2, b.f2) && same(a.t1, b.t1) && same(a.t2, b.t2) && a.bridged == b.bridged && a.ruptured == b.ruptured;
}

/// Particles in pairs (2k, 2k+1) with chosen gaps, and their pair records.
struct pairs_world {
  std::vector<double> x[3], v[3], w[3], r, m, inv_m, share, eq6;
  std::vector<std::uint32_t> partner;  // pair k: particles 2k and partner[k] = 2k + 1
  std::vector<dem::pair_state<double>> hist;
  std::vector<dem::contact_pair_base<double>> pc;
  int touching = 0, bridged_apart = 0, apart = 0, separated = 0;  // kinds of pair made

  dem::particle_view<double> view() const {
    return {{x[0].data(), x[1].data(), x[2].data()}, {v[0].data(), v[1].data(), v[2].data()},
            {w[0].data(), w[1].data(), w[2].data()}, r.data(), m.data(), inv_m.data(), share.data(), eq6.data()};
  }
};

dem::v3<double> random_vector(std::mt19937_64& g, double scale) {
  return {uniform(g, -scale, scale), uniform(g, -scale, scale), uniform(g, -scale, scale)};
}

pairs_world make_world(int n_pairs, const dem::contact_coeffs<double>& cc, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  pairs_world s;
  const auto add = [&](const dem::v3<double>& p, double radius, const dem::v3<double>& vel, const dem::v3<double>& om) {
    const double c[3] = {p.x, p.y, p.z}, u[3] = {vel.x, vel.y, vel.z}, o[3] = {om.x, om.y, om.z};
    for (int a = 0; a < 3; ++a) {
      s.x[a].push_back(c[a]);
      s.v[a].push_back(u[a]);
      s.w[a].push_back(o[a]);
    }
    const double mass = 2500.0 * 4.0 / 3.0 * 3.141592653589793 * radius * radius * radius;
    s.r.push_back(radius);
    s.m.push_back(mass);
    s.inv_m.push_back(1.0 / mass);
    s.share.push_back(uniform(g, 0.5e-12, 5e-12));
    s.eq6.push_back(uniform(g, 1e-12, 1e-11));
  };
  for (int k = 0; k < n_pairs; ++k) {
    const double ri = uniform(g, 0.8e-3, 1.2e-3), rj = uniform(g, 0.8e-3, 1.2e-3);
    dem::v3<double> u = random_vector(g, 1.0);
    u = (1.0 / std::sqrt(dem::norm2(u))) * u;
    dem::pair_state<double> h;
    const int kind = int(g() % 5);
    double gap;
    if (kind <= 1) {  // touching, bridged or not
      gap = -uniform(g, 0.0, 0.02) * ri;
      h.touching = 1;
      h.bridged = (unsigned char)(g() % 2);
      ++s.touching;
    } else if (kind == 2) {  // apart and bridged: within the rupture distance or beyond it
      gap = uniform(g, 0.0, 0.4) * ri;
      h.bridged = 1;
      ++s.bridged_apart;
    } else if (kind == 3) {  // apart without a bridge
      gap = uniform(g, 0.0, 0.1) * ri;
      ++s.apart;
    } else {  // just separated: the record still says touching
      gap = uniform(g, 0.0, 0.01) * ri;
      h.touching = 1;
      ++s.separated;
    }
    h.volume = h.bridged ? uniform(g, 1e-12, 1e-11) : 0.0;
    // history: zero (a fresh contact), along the normal (rotated to zero), small, or beyond
    // the Coulomb and rolling limits (slip)
    const int hk = int(g() % 4);
    const double fs_scale = hk == 3 ? 1e-1 : 1e-5, mr_scale = hk == 3 ? 1e-4 : 1e-9;
    if (h.touching && hk == 1) {
      h.c.fs = 1e-5 * u;
      h.c.mr = 1e-9 * u;
    } else if (h.touching && hk >= 2) {
      h.c.fs = random_vector(g, fs_scale);
      h.c.mr = random_vector(g, mr_scale);
    }
    const dem::v3<double> xi = random_vector(g, 0.05);
    add(xi, ri, random_vector(g, 0.5), random_vector(g, 50.0));
    add(xi + (ri + rj + gap) * u, rj, random_vector(g, 0.5), random_vector(g, 50.0));
    s.partner.push_back(std::uint32_t(2 * k + 1));
    s.hist.push_back(h);
  }
  const dem::particle_view<double> pv = s.view();
  for (int k = 0; k < n_pairs; ++k) s.pc.push_back(dem::pair_base(pv, cc, std::uint32_t(2 * k), s.partner[std::size_t(k)]));
  return s;
}

/// The packed evaluations: the portable lanes (SSE2), the AVX lanes (on a CPU with AVX), and
/// the force pass's choice.
enum class lanes { portable, avx, pass };

/// Pairs first .. first + n - 1 of s through pair_force() and through the packs (the bridge
/// forces too, where the model allows: bridges_packable()); every result and record must be the
/// same bits. Returns the number of lanes that slipped; counts the packed bridge evaluations.
int compare(const pairs_world& s, const dem::contact_coeffs<double>& cc, const model& liq, int first, int n, lanes path,
            int& packed_bridges) {
  const dem::particle_view<double> pv = s.view();
  std::vector<dem::pair_state<double>> ha = s.hist, hb = s.hist;
  std::vector<std::uint32_t> cand, cand_i, ev;
  std::vector<dem::separation<double>> cand_d;
  for (int k = 0; k < n; ++k) {
    const std::uint32_t p = std::uint32_t(first + k), i = 2 * p, j = s.partner[p];
    const dem::v3<double> d{pv.x[0][j] - pv.x[0][i], pv.x[1][j] - pv.x[1][i], pv.x[2][j] - pv.x[2][i]};
    cand.push_back(p);
    cand_i.push_back(i);
    cand_d.push_back({d, dem::norm2(d)});
    ev.push_back(std::uint32_t(k));
  }
  dem::pair_batch_scratch<double> out;
  out.ensure(std::size_t(n));
  const dem::pair_candidates<double> c{cand.data(), cand_i.data(), cand_d.data()};
  const bool bridges = dem::bridges_packable(liq);
  using bridge_law = dem::packed_bridge_law<capillary::laws::toroidal, double>;
  const bridge_law with_law{liq.kernel.law(), liq.kernel.fluid_factor()};
  const auto run = [&](const auto& with) {
    if (path == lanes::portable) {
      dem::packed_contacts_portable(pv, cc, hb.data(), s.pc.data(), s.partner.data(), c, ev.data(), std::size_t(n), out,
                                    with);
    } else if (path == lanes::avx) {
#if CAPILLARY_DEM_LANES_AVX
      dem::packed_contacts_avx(pv, cc, hb.data(), s.pc.data(), s.partner.data(), c, ev.data(), std::size_t(n), out, with);
#endif
    } else {
      dem::packed_pairs(pv, cc, liq, bridges, hb.data(), s.pc.data(), s.partner.data(), c, ev.data(), std::size_t(n), out);
    }
  };
  if (bridges) {
    run(with_law);
    packed_bridges += n;
  } else {
    run(dem::no_packed_bridge{});
  }
  const dem::pair_batch_results<double> packed(out, bridges);
  int slipped = 0;
  for (int k = 0; k < n; ++k) {
    const std::uint32_t p = cand[std::size_t(k)], i = cand_i[std::size_t(k)], j = s.partner[p];
    const dem::separation<double>& sd = cand_d[std::size_t(k)];
    const dem::pair_result<double> a = dem::pair_force(pv, cc, liq, i, j, ha[p], s.pc[p], sd.d, sd.d2);
    const dem::pair_result<double> b = dem::finish_pair(pv, liq, i, j, hb[p], sd.d2, packed.at(std::size_t(k)));
    INFO("pair " << p << " of " << first << " + " << n << ", lanes " << int(path) << ", packed bridges " << bridges);
    REQUIRE(same(a, b));
    REQUIRE(same(ha[p], hb[p]));
    slipped += ha[p].slip != 0;
  }
  return slipped;
}

}  // namespace

/// The lane operations on lanes a and b of lane type P: r[0..6][l] = a + b, a - b, a b, a / b,
/// sqrt(a), -a, (a < b ? a : b); gt[l] = a > b, eq[l] = a == b.
template <class P>
CAPILLARY_DEM_INLINE void lane_ops(const double* a, const double* b, double (*r)[4], bool* gt, bool* eq) noexcept {
  using T = dem::lane_traits<P>;
  const std::size_t at[4] = {0, 1, 2, 3};
  const P pa = T::gather(a, at), pb = T::gather(b, at);
  T::store(r[0], pa + pb);
  T::store(r[1], pa - pb);
  T::store(r[2], pa * pb);
  T::store(r[3], pa / pb);
  T::store(r[4], dem::lane_sqrt(pa));
  T::store(r[5], -pa);
  T::store(r[6], dem::select(pa < pb, pa, pb));
  for (std::size_t l = 0; l < T::size; ++l) {
    gt[l] = T::lane(pa > pb, l);
    eq[l] = T::lane(pa == pb, l);
  }
}
void portable_ops(const double* a, const double* b, double (*r)[4], bool* gt, bool* eq) {
  lane_ops<dem::pass_lanes_t<double>>(a, b, r, gt, eq);
}
#if CAPILLARY_DEM_LANES_AVX
__attribute__((target("avx"), noinline, flatten)) void avx_ops(const double* a, const double* b, double (*r)[4], bool* gt,
                                                               bool* eq) {
  lane_ops<dem::f64x4>(a, b, r, gt, eq);
}
#endif

TEST_CASE("lanes: each packed operation gives the scalar operation's bits", "[dem][lanes]") {
  std::mt19937_64 g(7);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 1e-310, -1e-310, 1e308};
  for (int k = 0; k < 200; ++k) xs.push_back(uniform(g, -10.0, 10.0) * std::pow(10.0, uniform(g, -20.0, 20.0)));
  bool avx = false;
#if CAPILLARY_DEM_LANES_AVX
  avx = dem::cpu_has_avx();
#endif
  int checked = 0;
  for (int path = 0; path < (avx ? 2 : 1); ++path)
    for (std::size_t k = 0; k + 1 < xs.size(); ++k)
      for (std::size_t q = 0; q < xs.size(); q += 7) {
        const std::size_t m = xs.size();
        const double a[4] = {xs[k], xs[(k + q) % m], xs[(k + 2 * q + 5) % m], xs[(3 * k + q) % m]};
        const double b[4] = {xs[(k + 3 * q + 1) % m], xs[q], xs[(5 * k + 1) % m], xs[(k + 1) % m]};
        double r[7][4] = {};
        bool gt[4] = {}, eq[4] = {};
        std::size_t lanes_n = dem::lane_traits<dem::pass_lanes_t<double>>::size;
        if (path == 0) {
          portable_ops(a, b, r, gt, eq);
        } else {
#if CAPILLARY_DEM_LANES_AVX
          avx_ops(a, b, r, gt, eq);
          lanes_n = 4;
#endif
        }
        for (std::size_t l = 0; l < lanes_n; ++l) {
          INFO("a = " << a[l] << ", b = " << b[l] << ", lane " << l << ", path " << path);
          CHECK(same(r[0][l], a[l] + b[l]));
          CHECK(same(r[1][l], a[l] - b[l]));
          CHECK(same(r[2][l], a[l] * b[l]));
          CHECK(same(r[3][l], a[l] / b[l]));
          CHECK(same(r[4][l], std::sqrt(a[l])));
          CHECK(same(r[5][l], -a[l]));
          CHECK(same(r[6][l], a[l] < b[l] ? a[l] : b[l]));
          CHECK(gt[l] == (a[l] > b[l]));
          CHECK(eq[l] == (a[l] == b[l]));
          ++checked;
        }
      }
  CHECK(checked > 0);
}

TEST_CASE("packed pair evaluation: the bits of pair_force() for every kind of pair and every list length",
          "[dem][lanes][determinism]") {
  const capillary::fluid<capillary::raw<double>> water{0.072, 20 * 3.141592653589793 / 180};
  const capillary::fluid<capillary::raw<double>> receding{0.072, 10 * 3.141592653589793 / 180, 1e-3};
  const law kernel = capillary::bind(capillary::laws::toroidal{}, water);
  const law kernel_r = capillary::bind(capillary::laws::toroidal{}, receding);
  const capillary::laws::lian_rupture rupture{};
  const capillary::viscous_bridge visc{};
  // liquid off; Eq. 5 bridges; Eq. 5 with hysteresis and the viscous force
  const model dry{kernel, rupture, water, false, false, 0.1, 0.0, kernel, false, false, visc};
  const model wet{kernel, rupture, water, true, false, 0.1, 0.0, kernel, false, false, visc};
  const model moving{kernel, rupture, receding, true, false, 0.1, 0.0, kernel_r, true, true, visc};
  int slipped = 0, ruptured_or_kept = 0, packed_bridges = 0;
  // the bridge forces are packable for Eq. 5 bridges without hysteresis and viscosity only
  // (the force pass packs them with CAPILLARY_DEM_PACKED_BRIDGES=1; here they are always checked)
  CHECK(dem::bridges_packable(wet));
  CHECK_FALSE(dem::bridges_packable(dry));
  CHECK_FALSE(dem::bridges_packable(moving));
  for (const dem::dashpot_mode mode : {dem::dashpot_mode::full, dem::dashpot_mode::no_tension, dem::dashpot_mode::slip_cut,
                                       dem::dashpot_mode::no_tension_slip_cut}) {
    dem::contact_params cp;
    cp.dp_mode = mode;
    const dem::contact_coeffs<double> cc = dem::make_contact_coeffs<double>(cp, 1e-6);
    const pairs_world s = make_world(64, cc, 11 + std::uint64_t(mode));
    REQUIRE(s.touching > 0);
    REQUIRE(s.bridged_apart > 0);
    REQUIRE(s.apart > 0);
    REQUIRE(s.separated > 0);
    for (const lanes path : {lanes::portable, lanes::avx, lanes::pass}) {
#if CAPILLARY_DEM_LANES_AVX
      if (path == lanes::avx && !dem::cpu_has_avx()) continue;
#else
      if (path == lanes::avx) continue;
#endif
      for (const model* liq : {&dry, &wet, &moving}) {
        // every length from 1 to 9 (a last pack padded with 1 to 3 copies), at several offsets, and all 64
        for (int n = 1; n <= 9; ++n)
          for (int first = 0; first + n <= 64; first += 13)
            slipped += compare(s, cc, *liq, first, n, path, packed_bridges);
        slipped += compare(s, cc, *liq, 0, 64, path, packed_bridges);
      }
    }
    ruptured_or_kept += s.bridged_apart;
  }
  CHECK(slipped > 0);  // the limits' selects took their slipping side in some lanes
  CHECK(ruptured_or_kept > 0);
  CHECK(packed_bridges > 0);
}

}  // namespace pair_batch_test

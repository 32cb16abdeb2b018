// SPDX-License-Identifier: MIT
// The hollow-cylinder scenario end to end on a tiny heap (a couple of hundred beads, a short
// procedure), and checkpoint/resume: a run interrupted at any step, saved and loaded into a new
// object, ends bitwise identical to the uninterrupted run.
#include <capillary/constants.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include "dem_analysis/tiny_card.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace hollow_cylinder_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace sc = capillary::dem::scenario;

namespace {

sc::cylinder_test tiny(double w, std::uint64_t seed = 7) { return test::tiny_card(w, seed); }

using cyl = sc::hollow_cylinder<>;

void require_same(const cyl& a, const cyl& b) {
  REQUIRE(a.steps() == b.steps());
  REQUIRE(a.time() == b.time());
  const auto fa = a.frame(), fb = b.frame();
  REQUIRE(fa.size() == fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    REQUIRE(fa.x[i] == fb.x[i]);
    REQUIRE(fa.y[i] == fb.y[i]);
    REQUIRE(fa.z[i] == fb.z[i]);
    REQUIRE(fa.vx[i] == fb.vx[i]);
    REQUIRE(fa.vy[i] == fb.vy[i]);
    REQUIRE(fa.vz[i] == fb.vz[i]);
    REQUIRE(fa.tag[i] == fb.tag[i]);
  }
  REQUIRE(a.state().stuck == b.state().stuck);
  REQUIRE(a.state().runaway == b.state().runaway);
}

}  // namespace

TEST_CASE("tiny dry heap runs end to end through every phase", "[dem][scenario]") {
  cyl h(tiny(0.0));
  std::vector<sc::phase> seen;
  h.set_phase_callback([&](sc::phase p) { seen.push_back(p); });
  h.generate();
  const std::size_t n0 = h.engine().size();
  CAPTURE(n0);
  REQUIRE(n0 > 100);
  REQUIRE(n0 < 400);
  // Mass: the packing stops before the next bead would exceed the target.
  CHECK(h.state().packed_mass <= h.card().mass_target());
  CHECK(h.state().packed_mass > h.card().mass_target() - 4.0 / 3.0 * capillary::constants<double>::pi * std::pow(1.25e-3, 3) * 2500);
  REQUIRE(h.run());
  CHECK(seen == std::vector<sc::phase>{sc::phase::settle, sc::phase::lift, sc::phase::rest, sc::phase::done});
  const sc::cylinder_result r = h.result();
  CHECK(r.deposit + r.stuck_to_wall + r.runaway == n0);
  CHECK(r.stuck_to_wall == 0);  // dry beads do not stick to the wall
  CHECK(r.t_lift >= r.t_settled);
  CHECK(r.t_removed > r.t_lift);
  // Removed once clear of the deposit (remove_when_clear), at the latest at fill top + clearance.
  CHECK((r.t_removed - r.t_lift) * h.card().lift_speed <= r.fill_top + 2 * 2 * 1.25e-3 + 2 * h.card().check_interval * h.card().lift_speed);
  CHECK(r.bridges == 0);
  // A heap of ~180 beads is about three bead diameters tall: its angle is not a physical
  // result, only a measurable one.
  CHECK(std::isfinite(r.angle.alpha_deg));
  CHECK(r.angle.alpha_deg < 60);
  CHECK_FALSE(h.engine().walls()[h.state().cylinder].active);
}

// remove_when_clear: the cylinder goes once it is clearance x 2 r_max above every bead below
// it and every bead above it moves with it. Checked at the removal itself (the phase callback
// runs right after it), and against the conservative rule (lift to fill top + clearance): the
// same beads are deposited and stuck, and the deposits' angles agree, while the lift is shorter.
TEST_CASE("the cylinder is removed as soon as it is clear of the deposit", "[dem][scenario]") {
  for (const double w : {0.0, 0.01}) {
    CAPTURE(w);
    sc::cylinder_test early = tiny(w), late = tiny(w);
    late.remove_when_clear = false;
    cyl a(early), b(late);
    double min_gap = 1e9;
    a.set_phase_callback([&](sc::phase p) {
      if (p != sc::phase::rest) return;
      const auto& s = a.engine();
      const double zb = s.walls()[a.state().cylinder].z_bottom;
      for (std::size_t i = 0; i < s.size(); ++i)
        min_gap = std::min(min_gap, zb - (s.position(2)[i] + s.radius()[i]));
    });
    a.generate();
    b.generate();
    REQUIRE(a.run());
    REQUIRE(b.run());
    const sc::cylinder_result ra = a.result(), rb = b.result();
    // the bottom edge was at least the clearance above every remaining bead's top
    CHECK(min_gap >= early.clearance * 2 * early.r_max);
    CHECK(ra.t_removed < rb.t_removed);
    CHECK(ra.t_lift == rb.t_lift);  // identical up to the lift
    CHECK(ra.deposit == rb.deposit);
    CHECK(ra.stuck_to_wall == rb.stuck_to_wall);
    // the deposits differ only by creep after the early removal (nothing touches the cylinder
    // then; the rest phases end at different times): measured 0 dry and wet with this card
    // (1.5e-5 deg wet with a longer one); 0.5 deg allowed, a small fraction of the tiny heap's
    // sector scatter
    CHECK(std::abs(ra.angle.alpha_deg - rb.angle.alpha_deg) < 0.5);
  }
}

// rest_hold = 0 asks for the condition at one check point, not for none: the falling packing
// is not at rest at the first check, so the settle must not end there.
TEST_CASE("rest_hold = 0 still needs one check point at rest", "[dem][scenario]") {
  sc::cylinder_test c = tiny(0.0);
  c.rest_hold = 0;
  cyl h(c);
  h.generate();
  while (h.state().ph == sc::phase::settle) h.advance();
  CHECK(h.state().t_settled > 10 * c.check_interval);
}

TEST_CASE("tiny wet heap: bridges form when the liquid is switched on", "[dem][scenario]") {
  cyl h(tiny(0.01));
  std::vector<sc::phase> seen;
  h.set_phase_callback([&](sc::phase p) { seen.push_back(p); });
  h.generate();
  std::size_t bridges_at_lift = 0, contacts_at_lift = 0;
  bool first = true;
  h.run({}, [&](const sc::progress_info& p) {
    if (p.ph == sc::phase::lift && first) {
      bridges_at_lift = p.bridges;
      contacts_at_lift = p.contacts;
      first = false;
    }
  });
  REQUIRE(h.done());
  CHECK(seen == std::vector<sc::phase>{sc::phase::settle, sc::phase::wet, sc::phase::lift, sc::phase::rest,
                                       sc::phase::done});
  // Bridges form on contact and outlive it up to the rupture distance: at the start of the lift
  // every touching pair is bridged.
  CHECK(contacts_at_lift > 0);
  CHECK(bridges_at_lift >= contacts_at_lift);
  const sc::cylinder_result r = h.result();
  CHECK(r.bridges > 0);
  CHECK(r.liquid_in_bridges > 0);
  CHECK(r.deposit + r.stuck_to_wall + r.runaway == r.particles_initial);
}

TEST_CASE("checkpoint and resume reproduce the uninterrupted run bitwise", "[dem][scenario][checkpoint]") {
  const double w = GENERATE(0.0, 0.01);
  cyl ref(tiny(w, 11));
  ref.generate();
  REQUIRE(ref.run());
  const std::uint64_t total = ref.steps();
  // One run interrupted twice, early (settle or wet phase) and late (lift or rest): the second
  // piece starts from the first checkpoint, the last from the second, and the end must be the
  // uninterrupted run's (so a resumed run also writes a checkpoint that resumes exactly).
  cyl a(tiny(w, 11));
  a.generate();
  cyl* current = &a;
  cyl pieces[2];
  int n = 0;
  for (const double frac : {w > 0 ? 0.2 : 0.1, w > 0 ? 0.9 : 0.6}) {
    CAPTURE(w, frac);
    const std::uint64_t stop_at = std::uint64_t(frac * double(total));
    cyl& h = *current;
    REQUIRE_FALSE(h.run([&] { return h.steps() >= stop_at; }));
    REQUIRE(h.steps() == stop_at);
    std::stringstream blob;
    h.save(blob);
    const sc::checkpoint_header hdr = sc::read_checkpoint_header(blob);
    CHECK(hdr.law == "toroidal");
    CHECK(hdr.rupture == "lian");
    cyl& b = pieces[n++];  // default card: everything comes from the checkpoint
    b.load(blob);
    CHECK(b.card().seed == 11);
    CHECK(b.current_phase() == h.current_phase());
    CHECK(b.steps() == stop_at);
    current = &b;
  }
  REQUIRE(current->run());
  require_same(ref, *current);
  const sc::cylinder_result ra = ref.result(), rb = current->result();
  CHECK(ra.angle.alpha_deg == rb.angle.alpha_deg);
  CHECK(ra.angle.alpha_silhouette_deg == rb.angle.alpha_silhouette_deg);
}

TEST_CASE("checkpoint reader refuses foreign or truncated data", "[dem][scenario][checkpoint]") {
  std::stringstream junk("definitely not a checkpoint");
  CHECK_THROWS_AS(sc::read_checkpoint_header(junk), sc::checkpoint_error);
  cyl a(tiny(0.0));
  a.generate();
  std::stringstream blob;
  a.save(blob);
  std::string s = blob.str();
  std::stringstream cut(s.substr(0, s.size() / 2));
  cyl b;
  CHECK_THROWS(b.load(cut));
}

TEST_CASE("invalid cards are rejected with the parameter named", "[dem][scenario]") {
  sc::cylinder_test c = tiny(0.0);
  c.diameter = -1;
  CHECK_THROWS_WITH(cyl(c), Catch::Matchers::Contains("diameter"));
  c = tiny(0.0);
  c.r_max = 0.5e-3;  // below r_min
  CHECK_THROWS_WITH(cyl(c), Catch::Matchers::Contains("r_max"));
  c = tiny(0.0);
  c.lift_speed = 0;
  CHECK_THROWS_WITH(cyl(c), Catch::Matchers::Contains("lift_speed"));
  // the engine's parameters are part of the card: sc::validate() checks them without a system
  // (the liquid acts only after the settle, so nothing else would refuse it before then)
  c = tiny(0.0);
  c.liquid.contact_angle = 2.0;  // above pi/2
  CHECK_THROWS_WITH(sc::validate(c), Catch::Matchers::Contains("contact_angle"));
  CHECK_THROWS_WITH(cyl(c), Catch::Matchers::Contains("contact_angle"));
  c = tiny(0.0);
  c.contact.fric = -0.1;
  CHECK_THROWS_WITH(sc::validate(c), Catch::Matchers::Contains("fric"));
  c = tiny(0.0);
  c.run.skin = -1e-3;
  CHECK_THROWS_WITH(sc::validate(c), Catch::Matchers::Contains("skin"));
  CHECK_NOTHROW(sc::validate(tiny(0.01)));
}

}  // namespace hollow_cylinder_test

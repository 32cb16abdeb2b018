// SPDX-License-Identifier: MIT
// One settled packing, many tests: a packing written in the settled callback and continued
// with another card (other water content, surface tension, contact angle, friction, lift
// speed, law parameter) ends bitwise where that card's run from scratch ends; a card that
// differs in what the settle reads is refused with the field named. Also: the settle's own
// friction gives a denser fill than the test's friction (the reason it exists).
#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include "dem_analysis/tiny_card.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

namespace packing_branch_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace sc = capillary::dem::scenario;

namespace {

// The tiny card of the scenario tests (tiny_card.hpp), seed 5.
sc::cylinder_test tiny(double w) { return test::tiny_card(w, 5); }

using cyl = sc::hollow_cylinder<>;

/// Runs `card` from scratch; when `packing` is given, writes the settled packing into it.
cyl from_scratch(const sc::cylinder_test& card, std::string* packing = nullptr,
                 const capillary::laws::toroidal& law = {}) {
  cyl h(card, law);
  if (packing)
    h.set_settled_callback([&h, packing] {
      std::ostringstream os;
      h.save(os);
      *packing = os.str();
    });
  REQUIRE(h.run());
  return h;
}

void require_same(const cyl& a, const cyl& b) {
  REQUIRE(a.steps() == b.steps());
  const auto fa = a.frame(), fb = b.frame();
  REQUIRE(fa.size() == fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    REQUIRE(fa.x[i] == fb.x[i]);
    REQUIRE(fa.z[i] == fb.z[i]);
    REQUIRE(fa.vx[i] == fb.vx[i]);
    REQUIRE(fa.tag[i] == fb.tag[i]);
  }
  const sc::cylinder_result ra = a.result(), rb = b.result();
  REQUIRE(ra.angle.alpha_deg == rb.angle.alpha_deg);
  REQUIRE(ra.bridges == rb.bridges);
  REQUIRE(ra.porosity_core == rb.porosity_core);
}

}  // namespace

TEST_CASE("a packing continued with another card equals that card's run from scratch", "[dem][scenario][packing]") {
  std::string packing;
  const cyl base = from_scratch(tiny(0.0), &packing);
  REQUIRE(!packing.empty());
  REQUIRE(base.result().porosity_core > 0.2);
  REQUIRE(base.result().porosity_core < 0.6);

  // The same card: the base run is its run from scratch.
  {
    cyl branched(tiny(0.0));
    std::istringstream is(packing);
    branched.start_from_packing(is, tiny(0.0));
    REQUIRE(branched.run());
    require_same(branched, base);
  }
  // Every field that acts only after the settle changed at once: another water content with
  // another fluid (w, gamma, theta), other friction and lift speed, and a law parameter (the
  // branched run takes this object's law). A field start_from_packing() did not take from the
  // card would leave the branched run on the packing's value and make it differ.
  sc::cylinder_test card = tiny(0.02);
  card.liquid.surface_tension = 0.04;
  card.liquid.contact_angle = 0.5;
  card.contact.fric = 0.4;
  card.contact.rr_fric = 0.1;
  card.lift_speed = 0.3;  // the tiny card lifts at 0.2 m/s
  capillary::laws::toroidal law;
  law.lambda = 0.3;
  const cyl scratch = from_scratch(card, nullptr, law);
  cyl branched(card, law);
  std::istringstream is(packing);
  branched.start_from_packing(is, card);
  REQUIRE(branched.run());
  require_same(branched, scratch);
  CHECK(branched.engine().law().lambda == 0.3);
}

TEST_CASE("a post-settle time step: the settle keeps dt, the later phases step with it, a packing branches to it",
          "[dem][scenario][packing]") {
  // The tiny card steps at dt = 2e-5 s (0.39 of the critical step); after the settle at
  // 2.5e-5 s (0.49, inside the engine's bound of 0.5; the check interval 2e-3 s and the wet
  // settle 0.02 s stay whole numbers of steps, 80 and 800).
  constexpr double dt2 = 2.5e-5;
  // The packing: the dry card up to the end of its settle (the settled callback).
  std::string packing;
  std::uint64_t settle_steps = 0;
  {
    cyl dry(tiny(0.0));
    dry.set_settled_callback([&] {
      std::ostringstream os;
      dry.save(os);
      packing = os.str();
      settle_steps = dry.steps();
    });
    while (packing.empty()) dry.advance();
  }
  REQUIRE(settle_steps > 0);
  const auto branch = [&packing](const sc::cylinder_test& c) {
    cyl h(c);
    std::istringstream is(packing);
    h.start_from_packing(is, c);
    return h;
  };
  sc::cylinder_test card = tiny(0.02);
  card.dt_after_settle = dt2;
  const cyl scratch = from_scratch(card);
  CHECK(scratch.engine().run_parameters().dt == dt2);
  CHECK(scratch.state().t_settled == Approx(double(settle_steps) * 2e-5).epsilon(1e-9));
  // simulated time = settle steps x 2e-5 + later steps x dt2 (the engine sums dt per step)
  CHECK(scratch.engine().time() ==
        Approx(double(settle_steps) * 2e-5 + double(scratch.steps() - settle_steps) * dt2).epsilon(1e-9));
  // The wet settle lasts wet_settle_time at the new step (800 steps, not 1,000).
  CHECK(scratch.state().t_lift - scratch.state().t_settled == Approx(card.wet_settle_time).margin(1e-9));

  // Branched from the dry card's packing: bitwise the run from scratch; and a checkpoint of it
  // in the lift (the engine's step is in the engine blob), resumed, the same again.
  {
    cyl branched = branch(card);
    while (branched.current_phase() != sc::phase::lift) branched.advance();
    for (int k = 0; k < 200; ++k) branched.advance();
    std::ostringstream os;
    branched.save(os);
    REQUIRE(branched.run());
    require_same(branched, scratch);
    cyl resumed(card);
    std::istringstream cs(os.str());
    resumed.load(cs);
    REQUIRE(resumed.engine().run_parameters().dt == dt2);
    REQUIRE(resumed.run());
    require_same(resumed, scratch);
  }
  // dt_after_settle equal to dt is the card without it, bit for bit (both branched).
  {
    sc::cylinder_test same = tiny(0.02);
    same.dt_after_settle = same.run.dt;
    cyl a = branch(same), b = branch(tiny(0.02));
    REQUIRE(a.run());
    REQUIRE(b.run());
    require_same(a, b);
  }
  // Beyond the stability bound: refused by name before the run starts, also for a packing.
  sc::cylinder_test fast = tiny(0.02);
  fast.dt_after_settle = 1e-4;
  CHECK_THROWS_WITH(cyl(fast).generate(), Catch::Contains("dt_after_settle"));
  cyl h(fast);
  std::istringstream is(packing);
  CHECK_THROWS_WITH(h.start_from_packing(is, fast), Catch::Contains("dt_after_settle"));
}

TEST_CASE("a packing is refused for a card that settles differently", "[dem][scenario][packing]") {
  std::string packing;
  (void)from_scratch(tiny(0.0), &packing);
  const auto refused = [&](sc::cylinder_test card, const std::string& field) {
    cyl h(card);
    std::istringstream is(packing);
    CHECK_THROWS_WITH(h.start_from_packing(is, card), Catch::Contains(field));
  };
  sc::cylinder_test c = tiny(0.0);
  c.seed = 6;
  refused(c, "seed");
  c = tiny(0.0);
  c.settle_fric = 0.2;
  refused(c, "settle_fric");
  c = tiny(0.0);
  c.diameter = 15e-3;
  refused(c, "diameter");
  c = tiny(0.0);
  c.run.dt = 1e-5;
  refused(c, "dt");
  c = tiny(0.0);
  c.contact.emod = 2e6;
  refused(c, "emod");
  // A checkpoint taken at any other moment is not a packing.
  cyl mid(tiny(0.0));
  for (int k = 0; k < 50; ++k) mid.advance();
  std::ostringstream os;
  mid.save(os);
  cyl h(tiny(0.0));
  std::istringstream is(os.str());
  CHECK_THROWS_WITH(h.start_from_packing(is, tiny(0.0)), Catch::Contains("not a settled packing"));
}

TEST_CASE("the settle's low friction packs the fill denser than the test's friction", "[dem][scenario][packing]") {
  // Same beads, same seed: with the test's mu = 0.25 during the settle the fill freezes looser.
  sc::cylinder_test low = tiny(0.0), high = tiny(0.0);
  high.settle_fric = high.contact.fric;
  cyl a(low), b(high);
  a.generate();
  b.generate();
  while (a.current_phase() == sc::phase::settle) a.advance();
  while (b.current_phase() == sc::phase::settle) b.advance();
  CAPTURE(a.state().porosity_bulk, b.state().porosity_bulk);
  CHECK(a.state().porosity_bulk < b.state().porosity_bulk);
  CHECK(a.state().fill_height < b.state().fill_height);
}

}  // namespace packing_branch_test

// SPDX-License-Identifier: MIT
// Writes the seed corpus of the checkpoint fuzz harness into the directory given: real
// checkpoints of a tiny wet card (D = 11 mm, about ten beads, so that each file is a few KB),
// one taken after the settle (a packing), one during the lift (bridges, wall histories, the
// cylinder moving) and one of the finished run. The same state on every run of the same build
// (not quite the same bytes: records are written verbatim, padding included). Usage:
// make_checkpoint_seeds DIR
#include "dem_analysis/tiny_card.hpp"

#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace sc = capillary::dem::scenario;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const sc::cylinder_test c = test::ten_bead_card();
  sc::hollow_cylinder<> h(c);
  const auto save = [&](const char* name) {
    std::ofstream os(dir + "/" + name, std::ios::binary | std::ios::trunc);
    h.save(os);
    std::printf("%s: phase %s, step %llu, %zu beads, %zu bridges\n", name, sc::to_string(h.current_phase()),
                static_cast<unsigned long long>(h.steps()), h.engine().size(), h.engine().bridges());
    if (!os) {
      std::fprintf(stderr, "cannot write %s/%s\n", dir.c_str(), name);
      return false;
    }
    return true;
  };
  bool ok = true;
  h.set_settled_callback([&] { ok = save("settled.bin") && ok; });
  h.generate();
  h.run([&] { return h.current_phase() == sc::phase::lift && h.steps() % 200 == 0; });
  ok = save("lift.bin") && ok;
  h.run();
  ok = save("done.bin") && ok;
  return ok ? 0 : 1;
}

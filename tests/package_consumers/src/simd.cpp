// A user of capillary::simd: four gaps in one Eigen batch, each lane equal to the scalar law.
#include <capillary/capillary.hpp>
#include <capillary/simd/eigen.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace capillary;
  using B = raw<batch<4>>;
  B::length r, h;
  B::volume V;
  B::surface_tension gamma;
  B::angle theta;
  const double gaps[4] = {0.0, 0.05e-3, 0.2e-3, 0.4e-3};
  for (int k = 0; k < 4; ++k) {
    r[k] = 1e-3;
    h[k] = gaps[k];
    V[k] = 1e-10;
    gamma[k] = 0.072;
    theta[k] = 0.0;
  }
  const auto F = laws::toroidal{}.force(pair_geometry<B>::spheres(r, r, h), fluid<B>{gamma, theta}, V);
  int bad = 0;
  for (int k = 0; k < 4; ++k) {
    const double s = laws::toroidal{}.force(pair_geometry<raw<double>>::spheres(1e-3, 1e-3, gaps[k]),
                                            fluid<raw<double>>{0.072, 0.0}, 1e-10);
    std::printf("simd lane %d: %.12g N (scalar %.12g N)\n", k, double(F[k]), s);
    bad += std::abs(double(F[k]) - s) > 1e-14 * s;
  }
  return bad;
}

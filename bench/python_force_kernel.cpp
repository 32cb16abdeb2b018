// SPDX-License-Identifier: MIT
/// \file
/// \brief The C++ side of bench/python_force.py: the batch kernel of laws.bench.cpp
///        (raw<batch<8>>, the law bound to one fluid for all pairs) on pairs read from a file,
///        timed in CPU time.
///
///   capillary_bench_python_kernel LAW IN.bin OUT.bin REPEATS
/// IN.bin: uint64 n, then n doubles each of r1, r2, gap, V (SI); gamma, theta in the file
/// after them (two doubles). Prints the best CPU seconds of REPEATS passes; OUT.bin gets the n
/// forces of the last pass (the script checks them against capillary.force).
#include <capillary/bound_law.hpp>
#include <capillary/laws.hpp>
#include <capillary/simd/eigen.hpp>

#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

constexpr int lanes = 8;
using B = capillary::batch<lanes>;
using U = capillary::raw<B>;

/// The law bound to the one fluid (capillary::bind: its fluid factor, where it has one,
/// evaluated once, as a DEM calls it), eight pairs per call.
template <class Law>
[[gnu::noipa]] void run(const Law& law, std::size_t n, const double* r1, const double* r2, const double* gap,
                        const double* V, const capillary::fluid<U>& f, double* out) {
  const auto bound = capillary::bind(law, f);
  for (std::size_t i = 0; i + lanes <= n; i += lanes) {
    const B a = Eigen::Map<const B>(r1 + i), b = Eigen::Map<const B>(r2 + i), h = Eigen::Map<const B>(gap + i),
            v = Eigen::Map<const B>(V + i);
    Eigen::Map<B>(out + i) = bound.force(capillary::pair_geometry<U>::spheres(a, b, h), v);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s LAW IN.bin OUT.bin REPEATS\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1];
  std::ifstream in(argv[2], std::ios::binary);
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  std::vector<double> col[4];
  for (auto& c : col) {
    c.resize(n);
    in.read(reinterpret_cast<char*>(c.data()), std::streamsize(n * sizeof(double)));
  }
  double gamma = 0, theta = 0;
  in.read(reinterpret_cast<char*>(&gamma), sizeof gamma);
  in.read(reinterpret_cast<char*>(&theta), sizeof theta);
  if (!in || n % lanes != 0) {
    std::fprintf(stderr, "bad input file (n must be a multiple of %d)\n", lanes);
    return 2;
  }
  const capillary::fluid<U> f{B::Constant(gamma), B::Constant(theta)};
  std::vector<double> out(n);
  const int repeats = std::stoi(argv[4]);
  double best = 1e300;
  bool found = false;
  capillary::for_each_type(capillary::all_laws{}, [&](auto tag) {
    using Law = decltype(tag);
    if (name != Law::name) return;
    found = true;
    for (int k = 0; k < repeats; ++k) {
      const double t0 = cpu_seconds();
      run(Law{}, n, col[0].data(), col[1].data(), col[2].data(), col[3].data(), f, out.data());
      best = std::min(best, cpu_seconds() - t0);
    }
  });
  if (!found) {
    std::fprintf(stderr, "unknown law %s\n", name.c_str());
    return 2;
  }
  std::ofstream o(argv[3], std::ios::binary);
  o.write(reinterpret_cast<const char*>(out.data()), std::streamsize(n * sizeof(double)));
  std::printf("%.9f\n", best);
  return 0;
}

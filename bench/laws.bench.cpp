// SPDX-License-Identifier: MIT
// Force-law throughput: `force/<law>/<policy>` for every law of capillary::all_laws and the
// policies double = raw<double>, float = raw<float>, units = si<double> (Boost.Units),
// batch = raw<batch<8>> (Eigen), bound = raw<double> through capillary::bind(law, fluid), one
// pair per call (the path a DEM's force pass takes), batch_bound = batch through bind, plus two anchors of the toroidal formula in the same
// binary: `force/toroidal/handwritten` (plain scalar loop, the law's operations written
// out) and `force/toroidal/c_vectorised` (plain C loop that GCC vectorises, c_reference.cpp).
//
// Fairness: every variant is one [[gnu::noipa]] function that evaluates all 4096 pairs of
// the same workload (workload.hpp) from structure-of-arrays inputs already in the variant's
// types and writes the forces to an output array; the timed loop calls it, then
// DoNotOptimize(out) + ClobberMemory(). noipa keeps the compiler from specialising one
// variant on constant arguments (lambda, gamma, theta) that another does not see.
// items_per_second = pairs evaluated per second. Run with bench/run.sh; the ratios go to
// docs/performance.md through bench/report.py. No timing is asserted anywhere.
#include <capillary/constants.hpp>
#include "workload.hpp"

#include <capillary/bound_law.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/laws.hpp>
#include <capillary/simd/eigen.hpp>
#include <capillary/units/boost_units.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_config.hpp"  // generated: CAPILLARY_BENCH_VARIANT, CAPILLARY_BENCH_FLAGS

namespace cb = capillary::bench;
using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::si;

namespace {

constexpr int batch_lanes = 8;
using batch_t = capillary::batch<batch_lanes>;

static_assert(cb::n_pairs % batch_lanes == 0, "the workload must fill whole batches");

// ---- inputs in each policy's own types, built once, outside every timed loop -----------

/// n_pairs values on a 64-byte boundary (inputs and outputs of every variant alike: with
/// malloc's 16-byte alignment, 32-byte vector stores split cache lines on some runs only).
template <class T>
struct aligned_array {
  alignas(64) T v[cb::n_pairs];
  T* data() { return v; }
  T& operator[](std::size_t i) { return v[i]; }
  const T& operator[](std::size_t i) const { return v[i]; }
};
template <class T>
std::unique_ptr<aligned_array<T>> make_array() { return std::make_unique<aligned_array<T>>(); }

template <class U>
struct soa {
  aligned_array<typename U::length> r1, r2, gap;
  aligned_array<typename U::volume> V;
};

template <class U>
std::unique_ptr<soa<U>> make_soa(const cb::workload& w) {
  using E = typename U::element;
  auto s = std::make_unique<soa<U>>();
  for (std::size_t i = 0; i < cb::n_pairs; ++i) {
    s->r1[i] = U::template from_si<typename U::length>(E(w.r1[i]));
    s->r2[i] = U::template from_si<typename U::length>(E(w.r2[i]));
    s->gap[i] = U::template from_si<typename U::length>(E(w.gap[i]));
    s->V[i] = U::template from_si<typename U::volume>(E(w.V[i]));
  }
  return s;
}

/// A policy's storage value holding v in every lane.
template <class U>
typename U::scalar splat(const typename U::element& v) {
  return capillary::math::broadcast<typename U::scalar>(v);
}

template <class U>
fluid<U> make_fluid() {
  using E = typename U::element;
  return fluid<U>{U::template from_si<typename U::surface_tension>(splat<U>(E(cb::gamma))),
                  U::template from_si<typename U::angle>(splat<U>(E(cb::theta)))};
}

// ---- the kernels: one opaque function per variant -------------------------------------

template <class Law, class U>
[[gnu::noipa, gnu::flatten]] void run_scalar(const Law& law, const soa<U>& in, const fluid<U>& f,
                               typename U::force* out) {
  for (std::size_t i = 0; i < cb::n_pairs; ++i)
    out[i] = law.force(pair_geometry<U>::spheres(in.r1[i], in.r2[i], in.gap[i]), f, in.V[i]);
}

template <class Law>
[[gnu::noipa, gnu::flatten]] void run_batch(const Law& law, const cb::workload& w, const fluid<raw<batch_t>>& f,
                              double* out) {
  using U = raw<batch_t>;
  for (std::size_t i = 0; i < cb::n_pairs; i += batch_lanes) {
    const batch_t r1 = Eigen::Map<const batch_t>(w.r1 + i);
    const batch_t r2 = Eigen::Map<const batch_t>(w.r2 + i);
    const batch_t gap = Eigen::Map<const batch_t>(w.gap + i);
    const batch_t V = Eigen::Map<const batch_t>(w.V + i);
    const batch_t F = law.force(pair_geometry<U>::spheres(r1, r2, gap), f, V);
    Eigen::Map<batch_t>(out + i) = F;
  }
}

// The law bound to the fluid once (capillary::bind), then one pair per call: the path a DEM's
// force pass takes (raw<double>), and the same binding over batches.
template <class Law, class U>
[[gnu::noipa, gnu::flatten]] void run_bound(const capillary::bound_law<Law, U>& k, const soa<U>& in,
                                            typename U::force* out) {
  for (std::size_t i = 0; i < cb::n_pairs; ++i)
    out[i] = k.force(pair_geometry<U>::spheres(in.r1[i], in.r2[i], in.gap[i]), in.V[i]);
}

template <class Law>
[[gnu::noipa, gnu::flatten]] void run_batch_bound(const capillary::bound_law<Law, raw<batch_t>>& k,
                                                  const cb::workload& w, double* out) {
  using U = raw<batch_t>;
  for (std::size_t i = 0; i < cb::n_pairs; i += batch_lanes) {
    const batch_t r1 = Eigen::Map<const batch_t>(w.r1 + i);
    const batch_t r2 = Eigen::Map<const batch_t>(w.r2 + i);
    const batch_t gap = Eigen::Map<const batch_t>(w.gap + i);
    const batch_t V = Eigen::Map<const batch_t>(w.V + i);
    const batch_t F = k.force(pair_geometry<U>::spheres(r1, r2, gap), V);
    Eigen::Map<batch_t>(out + i) = F;
  }
}

// The toroidal law's operations written out by hand (laws/toroidal.hpp, paper Eqs. 3-4,
// sphere-sphere branch), per pair, including its cos(theta), the h > 0 and the V > 0 guards.
[[gnu::noipa, gnu::flatten]] void toroidal_handwritten(const double* r1, const double* r2, const double* gap,
                                         const double* V, double gamma, double theta,
                                         double lambda, double* out) {
  const double pi = capillary::constants<double>::pi;
  for (std::size_t i = 0; i < cb::n_pairs; ++i) {
    const double R = 2 * r1[i] * r2[i] / (r1[i] + r2[i]);
    const double lR = lambda * R;
    const double h = gap[i] < lR ? lR : gap[i];
    const double root = std::sqrt(h * h + 2 * V[i] / (pi * R));
    const double s = h > 0 ? h / root : 0.0;
    const double F = 2 * pi * R * gamma * std::cos(theta) * (1 - s);
    out[i] = V[i] > 0 ? F : 0.0;  // no liquid, no bridge
  }
}

// ---- benchmarks -------------------------------------------------------------------------

void finish(benchmark::State& st) {
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(cb::n_pairs));
}

template <class Law, class U>
void bm_scalar(benchmark::State& st) {
  const Law law{};
  const auto in = make_soa<U>(cb::the_workload());
  const fluid<U> f = make_fluid<U>();
  const auto out = make_array<typename U::force>();
  for (auto _ : st) {
    run_scalar(law, *in, f, out->data());
    benchmark::DoNotOptimize(out->data());
    benchmark::ClobberMemory();
  }
  finish(st);
}

template <class Law>
void bm_batch(benchmark::State& st) {
  const Law law{};
  const cb::workload& w = cb::the_workload();
  const fluid<raw<batch_t>> f = make_fluid<raw<batch_t>>();
  const auto out = make_array<double>();
  for (auto _ : st) {
    run_batch(law, w, f, out->data());
    benchmark::DoNotOptimize(out->data());
    benchmark::ClobberMemory();
  }
  finish(st);
}

template <class Law>
void bm_bound(benchmark::State& st) {
  using U = raw<double>;
  const auto k = capillary::bind(Law{}, make_fluid<U>());
  const auto in = make_soa<U>(cb::the_workload());
  const auto out = make_array<double>();
  for (auto _ : st) {
    run_bound(k, *in, out->data());
    benchmark::DoNotOptimize(out->data());
    benchmark::ClobberMemory();
  }
  finish(st);
}

template <class Law>
void bm_batch_bound(benchmark::State& st) {
  const auto k = capillary::bind(Law{}, make_fluid<raw<batch_t>>());
  const cb::workload& w = cb::the_workload();
  const auto out = make_array<double>();
  for (auto _ : st) {
    run_batch_bound(k, w, out->data());
    benchmark::DoNotOptimize(out->data());
    benchmark::ClobberMemory();
  }
  finish(st);
}

void bm_handwritten(benchmark::State& st) {
  const cb::workload& w = cb::the_workload();
  const auto out = make_array<double>();
  for (auto _ : st) {
    toroidal_handwritten(w.r1, w.r2, w.gap, w.V, cb::gamma, cb::theta, cb::lambda, out->data());
    benchmark::DoNotOptimize(out->data());
    benchmark::ClobberMemory();
  }
  finish(st);
}

void bm_c_vectorised(benchmark::State& st) {
  const cb::workload& w = cb::the_workload();
  const auto out = make_array<double>();
  for (auto _ : st) {
    cb::toroidal_c_loop(cb::n_pairs, w.r1, w.r2, w.gap, w.V, cb::gamma, cb::theta, cb::lambda,
                        out->data());
    benchmark::DoNotOptimize(out->data());
    benchmark::ClobberMemory();
  }
  finish(st);
}

// ---- once, untimed: every variant computes the same forces ------------------------------

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& ref) {
  double m = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double d = std::abs(a[i] - ref[i]) / std::max(std::abs(ref[i]), 1e-300);
    m = std::isfinite(a[i]) == std::isfinite(ref[i]) ? std::max(m, d) : INFINITY;
  }
  return m;
}

template <class U, class Law>
std::vector<double> forces_scalar(const Law& law) {
  const auto in = make_soa<U>(cb::the_workload());
  const auto F = make_array<typename U::force>();
  run_scalar(law, *in, make_fluid<U>(), F->data());
  std::vector<double> out;
  for (const auto& x : F->v) out.push_back(double(U::template si_value<typename U::force>(x)));
  return out;
}

template <class Law>
std::vector<double> forces_double(const Law& law) {
  return forces_scalar<raw<double>>(law);
}

template <class Law>
std::vector<double> forces_bound(const Law& law) {
  const auto in = make_soa<raw<double>>(cb::the_workload());
  const auto out = make_array<double>();
  run_bound(capillary::bind(law, make_fluid<raw<double>>()), *in, out->data());
  return std::vector<double>(out->v, out->v + cb::n_pairs);
}

template <class Law>
std::vector<double> forces_batch_bound(const Law& law) {
  const auto out = make_array<double>();
  run_batch_bound(capillary::bind(law, make_fluid<raw<batch_t>>()), cb::the_workload(), out->data());
  return std::vector<double>(out->v, out->v + cb::n_pairs);
}

template <class Law>
std::vector<double> forces_batch(const Law& law) {
  const auto out = make_array<double>();
  run_batch(law, cb::the_workload(), make_fluid<raw<batch_t>>(), out->data());
  return std::vector<double>(out->v, out->v + cb::n_pairs);
}

// Records max |F - F_double| / F_double per variant in the JSON context ("check/...").
// Limits: 1e-12 for same-precision variants (they differ only by rounding: operation order,
// FMA contraction), 1e-4 for float. A miss is printed, not fatal: this is a benchmark.
bool check(const std::string& key, const std::vector<double>& got, const std::vector<double>& ref,
           double limit) {
  const double d = max_rel_diff(got, ref);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", d);
  benchmark::AddCustomContext("check/" + key, buf);
  if (!(d <= limit)) {
    std::fprintf(stderr, "capillary_bench: WARNING %s differs from force/<law>/double by %s (limit %g)\n",
                 key.c_str(), buf, limit);
    return false;
  }
  return true;
}

/// The machine kind of docs/performance.md's tables: the widest x86 vector ISA the CPU has.
std::string machine_kind() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "x86-64 AVX-512";
  if (__builtin_cpu_supports("avx2")) return "x86-64 AVX2";
  return "x86-64";
#else
  return "other";
#endif
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto p = line.find(':');
      return p == std::string::npos ? line : line.substr(p + 2);
    }
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::AddCustomContext("machine_kind", machine_kind());
  benchmark::AddCustomContext("compiler", __VERSION__);
  benchmark::AddCustomContext("variant", CAPILLARY_BENCH_VARIANT);
  benchmark::AddCustomContext("flags", CAPILLARY_BENCH_FLAGS);
  benchmark::AddCustomContext("eigen_simd", Eigen::SimdInstructionSetsInUse());
  benchmark::AddCustomContext("batch_lanes", std::to_string(batch_lanes));
  benchmark::AddCustomContext("workload", "4096 pairs; r1,r2 U[1,1.25] mm; gap U[0,0.5] mm; "
                                          "V U[1e-12,1e-10] m^3; gamma 0.072 N/m; theta 20 deg; "
                                          "lambda 0.1; seed " + std::to_string(cb::seed));
  std::string laws;

  capillary::for_each_type(capillary::all_laws{}, [&](auto tag) {
    using Law = decltype(tag);
    static_assert(capillary::is_capillary_law_for_v<Law, raw<batch_t>>, "see capillary/laws/law_concept.hpp");
    const std::string base = std::string("force/") + Law::name + "/";
    laws += (laws.empty() ? "" : ",") + std::string(Law::name);
    benchmark::RegisterBenchmark((base + "double").c_str(), bm_scalar<Law, raw<double>>);
    benchmark::RegisterBenchmark((base + "float").c_str(), bm_scalar<Law, raw<float>>);
    benchmark::RegisterBenchmark((base + "units").c_str(), bm_scalar<Law, si<double>>);
    benchmark::RegisterBenchmark((base + "batch").c_str(), bm_batch<Law>);
    benchmark::RegisterBenchmark((base + "bound").c_str(), bm_bound<Law>);
    benchmark::RegisterBenchmark((base + "batch_bound").c_str(), bm_batch_bound<Law>);

    const Law law{};
    const std::vector<double> ref = forces_double(law);
    check(Law::name + std::string("/float"), forces_scalar<raw<float>>(law), ref, 1e-4);
    check(Law::name + std::string("/units"), forces_scalar<si<double>>(law), ref, 1e-12);
    check(Law::name + std::string("/batch"), forces_batch(law), ref, 1e-12);
    check(Law::name + std::string("/bound"), forces_bound(law), ref, 1e-12);
    check(Law::name + std::string("/batch_bound"), forces_batch_bound(law), ref, 1e-12);
    if constexpr (std::is_same_v<Law, capillary::laws::toroidal>) {
      const cb::workload& w = cb::the_workload();
      std::vector<double> hw(cb::n_pairs), cv(cb::n_pairs);
      toroidal_handwritten(w.r1, w.r2, w.gap, w.V, cb::gamma, cb::theta, cb::lambda, hw.data());
      cb::toroidal_c_loop(cb::n_pairs, w.r1, w.r2, w.gap, w.V, cb::gamma, cb::theta, cb::lambda, cv.data());
      check("toroidal/handwritten", hw, ref, 1e-12);
      check("toroidal/c_vectorised", cv, ref, 1e-12);
    }
  });
  benchmark::AddCustomContext("laws", laws);
  benchmark::RegisterBenchmark("force/toroidal/handwritten", bm_handwritten);
  benchmark::RegisterBenchmark("force/toroidal/c_vectorised", bm_c_vectorised);

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Eigen batch math traits (simd/eigen.hpp): the packet select and the uniform-lane cos fast
// path must give, lane by lane, exactly what the scalar expression gives (bit-identical:
// both paths do the same IEEE operation per lane, so the expected value is the scalar
// `m ? a : b` / std::cos of that lane, compared with ==). Lanes include NaN, +-0 and +-inf.
#include <capillary/simd/eigen.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>
#include <random>

namespace eigen_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace {

template <class B>
bool same_bits(typename B::Scalar x, typename B::Scalar y) {
  return std::memcmp(&x, &y, sizeof x) == 0;
}

template <class B>
B lanes(std::initializer_list<double> v) {
  B b;
  int i = 0;
  for (double x : v)
    if (i < B::SizeAtCompileTime) b[i++] = typename B::Scalar(x);
  return b;
}

constexpr double qnan = std::numeric_limits<double>::quiet_NaN();
constexpr double pinf = std::numeric_limits<double>::infinity();

}  // namespace

TEMPLATE_TEST_CASE("batch sqrt is std::sqrt lane by lane, bit for bit", "[simd][sqrt]", (capillary::batch<8>),
                   (capillary::batch<16>), (capillary::batch<4>), (capillary::batch<2>), (capillary::batch<3>),
                   (capillary::batch<12>), (capillary::batch<4, float>), (capillary::batch<8, float>),
                   (capillary::batch<16, float>), (capillary::batch<3, float>), (capillary::batch<20, float>)) {
  // The expected value is std::sqrt of each lane (IEEE: correctly rounded). Eigen's own packet
  // sqrt is an approximation for float (every x86 build) and for double with AVX-512
  // (simd/eigen.hpp), so those cases fail without the header's replacement.
  using B = TestType;
  using S = typename B::Scalar;
  const double denormal = double(std::numeric_limits<S>::denorm_min()) * 123.0;
  std::vector<double> xs = {0.0, -0.0, pinf, qnan, -1.0, denormal, 2.0, 1e-300, 1e300, 0.5, 1e-40, 3e38};
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  for (int k = 0; k < 400; ++k) xs.push_back(std::pow(10.0, u(g) * (sizeof(S) == 4 ? 3.0 : 25.0)) * (1.0 + 1e-3 * u(g)));
  int checked = 0;
  for (std::size_t k0 = 0; k0 < xs.size(); k0 += std::size_t(B::SizeAtCompileTime)) {
    B x;
    for (int l = 0; l < B::SizeAtCompileTime; ++l) x[l] = S(xs[(k0 + std::size_t(l)) % xs.size()]);
    const B r = capillary::math::sqrt(x);
    for (int l = 0; l < B::SizeAtCompileTime; ++l) {
      INFO("lane " << l << ", x = " << x[l]);
      CHECK(same_bits<B>(r[l], std::sqrt(x[l])));
      ++checked;
    }
  }
  CHECK(checked >= int(xs.size()));
}

TEMPLATE_TEST_CASE("batch select matches the scalar conditional lane by lane", "[simd][select]",
                   (capillary::batch<8>), (capillary::batch<4>), (capillary::batch<2>),
                   (capillary::batch<8, float>), (capillary::batch<3>)) {
  using B = TestType;
  using S = typename B::Scalar;
  namespace m = capillary::math;
  constexpr int n = B::SizeAtCompileTime;
  const double xs[8] = {1.0, -0.0, qnan, 2.5, pinf, 3.0, -pinf, 0.0};
  const double ys[8] = {2.0, 0.0, 1.0, 2.5, 1.0, qnan, -pinf, -1.0};
  B x, y, a, b;
  for (int i = 0; i < n; ++i) {
    x[i] = S(xs[i]);
    y[i] = S(ys[i]);
    a[i] = S(10 + i);
    b[i] = S(-20 - i);
  }
  const B lt = m::select(x < y, a, b), le = m::select(x <= y, a, b), gt = m::select(x > y, a, b),
          ge = m::select(x >= y, a, b), eq = m::select(x == y, a, b), ne = m::select(x != y, a, b);
  const B mx = m::max(x, y), mn = m::min(x, y);
  for (int i = 0; i < n; ++i) {
    CAPTURE(i, x[i], y[i]);
    CHECK(same_bits<B>(lt[i], x[i] < y[i] ? a[i] : b[i]));
    CHECK(same_bits<B>(le[i], x[i] <= y[i] ? a[i] : b[i]));
    CHECK(same_bits<B>(gt[i], x[i] > y[i] ? a[i] : b[i]));
    CHECK(same_bits<B>(ge[i], x[i] >= y[i] ? a[i] : b[i]));
    CHECK(same_bits<B>(eq[i], x[i] == y[i] ? a[i] : b[i]));
    CHECK(same_bits<B>(ne[i], x[i] != y[i] ? a[i] : b[i]));
    // math::max/min are select(a < b, b, a) / select(b < a, b, a), as for scalars.
    CHECK(same_bits<B>(mx[i], x[i] < y[i] ? y[i] : x[i]));
    CHECK(same_bits<B>(mn[i], y[i] < x[i] ? y[i] : x[i]));
  }
  // Comparisons against a scalar constant (Eigen builds a constant expression).
  const B pos = m::select(x > S(0), a, b);
  for (int i = 0; i < n; ++i) CHECK(same_bits<B>(pos[i], x[i] > S(0) ? a[i] : b[i]));
  // Operands that are expressions: with packet access (abs) and without (a lambda).
  const B ab = m::select(x.abs() < y, a, b);
  const B lam = m::select(x.unaryExpr([](S v) { return v + S(1); }) < y, a, b);
  for (int i = 0; i < n; ++i) {
    CHECK(same_bits<B>(ab[i], std::abs(x[i]) < y[i] ? a[i] : b[i]));
    CHECK(same_bits<B>(lam[i], x[i] + S(1) < y[i] ? a[i] : b[i]));
  }
}

TEMPLATE_TEST_CASE("batch cos: uniform lanes and mixed lanes agree with std::cos", "[simd][cos]",
                   (capillary::batch<8>), (capillary::batch<4>), (capillary::batch<8, float>)) {
  using B = TestType;
  using S = typename B::Scalar;
  namespace m = capillary::math;
  constexpr int n = B::SizeAtCompileTime;
  // Uniform lanes (the fast path for double): every lane is std::cos of the angle.
  for (double th : {0.0, -0.0, 0.349065850398866, 1.5, 3.0, 100.0}) {
    // An array, not B::Constant(...) itself: math::cos of that expression type would take the
    // generic math_traits (Eigen's lane-wise cos) and never reach the uniform path.
    const B u = B::Constant(S(th));
    const B c = m::cos(u);
    const B ref = u.cos();  // Eigen's lane-wise evaluation
    for (int i = 0; i < n; ++i) {
      CAPTURE(th, i);
      CHECK(same_bits<B>(c[i], ref[i]));
    }
  }
  // Mixed lanes, a NaN lane (must stay NaN and not leak), an infinite lane.
  B x = lanes<B>({0.1, 0.2, qnan, 0.4, pinf, 0.6, 0.7, 0.8});
  const B c = m::cos(x);
  const B ref = x.cos();
  for (int i = 0; i < n; ++i) {
    CAPTURE(i, x[i]);
    if (std::isnan(ref[i]))
      CHECK(std::isnan(c[i]));
    else
      CHECK(same_bits<B>(c[i], ref[i]));
  }
  // Equal lanes but one, the last or lane 1 (the uniform test compares every packet of the batch,
  // not only the first): the lane-wise path, every lane its own cosine.
  for (int odd : {n - 1, 1}) {
    B z = B::Constant(S(0.5));
    z[odd] = S(0.7);
    const B cz = m::cos(z);
    for (int i = 0; i < n; ++i) {
      CAPTURE(odd, i);
      CHECK(same_bits<B>(cz[i], S(std::cos(z[i]))));
    }
  }
  // A NaN in lane 0 with otherwise equal lanes takes the lane-wise path.
  B y = B::Constant(S(0.5));
  y[0] = S(qnan);
  const B cy = m::cos(y);
  const B refy = y.cos();
  CHECK(std::isnan(cy[0]));
  for (int i = 1; i < n; ++i) CHECK(same_bits<B>(cy[i], refy[i]));
}

// The uniform path (simd/eigen.hpp: one std::cos for a batch whose lanes are equal): whatever
// the order of angles, every result is std::cos of the angle of that call: alternating angles,
// -0 after +0 (equal as values, cos(-0) == cos(+0) == 1), all-NaN lanes (never equal, so the
// lane-wise path) and an infinite angle (cos is NaN).
TEMPLATE_TEST_CASE("batch cos: the uniform path returns each call's own angle's cosine",
                   "[simd][cos]", (capillary::batch<8>), (capillary::batch<4>)) {
  using B = TestType;
  using S = typename B::Scalar;
  namespace m = capillary::math;
  const S a = S(0.349065850398866), b = S(1.2);
  for (S th : {a, a, b, a, S(0.0), S(-0.0), S(qnan), a, S(-a), S(pinf), b}) {
    const B u = B::Constant(th);  // an array (see the test above)
    const B c = m::cos(u);
    for (int i = 0; i < B::SizeAtCompileTime; ++i) {
      CAPTURE(th, i);
      if (std::isnan(th) || std::isinf(th))
        CHECK(std::isnan(c[i]));
      else
        CHECK(same_bits<B>(c[i], std::cos(th)));
    }
  }
}

TEMPLATE_TEST_CASE("batch pow with a scalar exponent is std::pow per lane", "[simd][pow]",
                   (capillary::batch<8>), (capillary::batch<4, float>)) {
  using B = TestType;
  using S = typename B::Scalar;
  namespace m = capillary::math;
  const B x = lanes<B>({1e-4, 0.5, 1.0, 2.0, 0.0, 1e-12, 37.5, pinf});
  for (S p : {S(-0.53), S(0.34), S(2), S(0.5)}) {
    const B y = m::pow(x, p);
    for (int i = 0; i < B::SizeAtCompileTime; ++i) {
      CAPTURE(x[i], p);
      CHECK(same_bits<B>(y[i], S(std::pow(x[i], p))));
    }
  }
  // An array exponent keeps Eigen's lane-wise pow (no bit-identity claimed: 1e-6 relative).
  const B e = B::Constant(S(0.25));
  const B z = m::pow(B::Constant(S(16)), e);
  for (int i = 0; i < B::SizeAtCompileTime; ++i) CHECK(std::abs(z[i] - S(2)) <= S(1e-6) * S(2));
}

}  // namespace eigen_test

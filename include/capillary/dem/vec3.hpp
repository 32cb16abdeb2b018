// SPDX-License-Identifier: MIT
/// \file
/// \brief A minimal 3-vector used inside the DEM kernels (plain aggregate, no aliasing
///        surprises, no expression templates); the public API speaks Eigen::Matrix<S,3,1>.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cmath>

namespace capillary::dem {

template <class S>
struct v3 {
  S x, y, z;
};

template <class S> inline v3<S> operator+(const v3<S>& a, const v3<S>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class S> inline v3<S> operator-(const v3<S>& a, const v3<S>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class S> inline v3<S> operator-(const v3<S>& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class S> inline v3<S> operator*(const S& s, const v3<S>& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
template <class S> inline v3<S>& operator+=(v3<S>& a, const v3<S>& b) noexcept { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
template <class S> inline v3<S>& operator-=(v3<S>& a, const v3<S>& b) noexcept { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
template <class S> inline S dot(const v3<S>& a, const v3<S>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class S> inline v3<S> cross(const v3<S>& a, const v3<S>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class S> inline S norm2(const v3<S>& a) noexcept { return dot(a, a); }

}  // namespace capillary::dem

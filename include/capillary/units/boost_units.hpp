// SPDX-License-Identifier: MIT
/// \file
/// \brief `si<T>` policy: every quantity is a Boost.Units SI quantity over T.
///
/// With this policy a law body that mixes dimensions (a length where a volume is
/// expected, `log` of a length, Eq. 14 without g) does not compile. The quantities are
/// thin wrappers of T (`sizeof(si<double>::force) == sizeof(double)`), so the kernels cost
/// what the raw ones cost; bench/ measures it. CMake component: `capillary::units`.
#pragma once

#include <capillary/constants.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

#include <boost/units/cmath.hpp>
#include <boost/units/pow.hpp>
#include <boost/units/quantity.hpp>
#include <boost/units/systems/si.hpp>
#include <boost/units/systems/si/prefixes.hpp>

#include <cmath>

namespace capillary {

/// Boost.Units SI policy.
template <class T = double>
struct si {
  using scalar = T;
  using element = T;
  using number = T;  // dimensionless quantities convert implicitly to T
  using length = boost::units::quantity<boost::units::si::length, T>;
  using area = boost::units::quantity<boost::units::si::area, T>;
  using volume = boost::units::quantity<boost::units::si::volume, T>;
  using force = boost::units::quantity<boost::units::si::force, T>;
  using surface_tension = boost::units::quantity<boost::units::si::surface_tension, T>;
  using angle = boost::units::quantity<boost::units::si::plane_angle, T>;
  using pressure = boost::units::quantity<boost::units::si::pressure, T>;
  using mass_density = boost::units::quantity<boost::units::si::mass_density, T>;
  using acceleration = boost::units::quantity<boost::units::si::acceleration, T>;
  using mass = boost::units::quantity<boost::units::si::mass, T>;
  using energy = boost::units::quantity<boost::units::si::energy, T>;
  using velocity = boost::units::quantity<boost::units::si::velocity, T>;
  using viscosity = boost::units::quantity<boost::units::si::dynamic_viscosity, T>;

  template <class Q>
  static CAPILLARY_FN Q from_si(const T& v) noexcept { return Q::from_value(v); }
  template <class Q>
  static CAPILLARY_FN T si_value(const Q& q) noexcept { return q.value(); }
  static CAPILLARY_FN number radians(const angle& a) noexcept { return a.value(); }
};

}  // namespace capillary

namespace capillary::math {

/// Math on Boost.Units quantities: roots change the dimension, transcendental functions
/// accept only dimensionless arguments (or plane angles for the trigonometric ones).
template <class Unit, class Y>
struct math_traits<boost::units::quantity<Unit, Y>> {
  using Q = boost::units::quantity<Unit, Y>;
  using element = Y;
  using mask = bool;
  static CAPILLARY_FN auto sqrt(const Q& x) { return boost::units::sqrt(x); }
  static CAPILLARY_FN auto cbrt(const Q& x) { return boost::units::root<3>(x); }
  static CAPILLARY_FN auto cos(const Q& x) { return Y(boost::units::cos(x)); }
  static CAPILLARY_FN auto sin(const Q& x) { return Y(boost::units::sin(x)); }
  static CAPILLARY_FN auto tan(const Q& x) { return Y(boost::units::tan(x)); }
  static CAPILLARY_FN Q abs(const Q& x) { return boost::units::abs(x); }
  // Dimensionless only: Y(x) exists only for dimensionless quantities.
  static CAPILLARY_FN Y log(const Q& x) { return std::log(Y(x)); }
  static CAPILLARY_FN Y exp(const Q& x) { return std::exp(Y(x)); }
  template <class P>
  static CAPILLARY_FN Y pow(const Q& x, const P& p) { return std::pow(Y(x), p); }
  template <class M>
  static CAPILLARY_FN Q select(const M& m, const Q& a, const Q& b) { return m ? a : b; }
  static CAPILLARY_FN Q broadcast(const Y& v) { return Q::from_value(v); }
};

}  // namespace capillary::math

namespace capillary::units {

/// SI units for building quantities: `1e-3 * units::meters`, `0.072 * units::newtons / units::meter`.
using boost::units::si::cubic_meter;
using boost::units::si::cubic_meters;
using boost::units::si::joule;
using boost::units::si::joules;
using boost::units::si::kilogram_per_cubic_meter;
using boost::units::si::meter;
using boost::units::si::meter_per_second;
using boost::units::si::meter_per_second_squared;
using boost::units::si::meters;
using boost::units::si::meters_per_second;
using boost::units::si::meters_per_second_squared;
using boost::units::si::newton;
using boost::units::si::newtons;
using boost::units::si::pascal;
using boost::units::si::radian;
using boost::units::si::radians;
using boost::units::si::second;
using boost::units::si::seconds;

/// Named constructors for the common non-SI inputs; each states its factor once.
template <class T = double>
inline typename si<T>::length millimeters(T v) { return si<T>::length::from_value(v * T(1e-3)); }
template <class T = double>
inline typename si<T>::length micrometers(T v) { return si<T>::length::from_value(v * T(1e-6)); }
template <class T = double>
inline typename si<T>::volume cubic_millimeters(T v) { return si<T>::volume::from_value(v * T(1e-9)); }
template <class T = double>
inline typename si<T>::volume microliters(T v) { return si<T>::volume::from_value(v * T(1e-9)); }
template <class T = double>
inline typename si<T>::volume nanoliters(T v) { return si<T>::volume::from_value(v * T(1e-12)); }
template <class T = double>
inline typename si<T>::surface_tension newtons_per_meter(T v) { return si<T>::surface_tension::from_value(v); }
template <class T = double>
inline typename si<T>::surface_tension millinewtons_per_meter(T v) {
  return si<T>::surface_tension::from_value(v * T(1e-3));
}
/// A dynamic viscosity given in Pa s (water at 20 C: 1.0e-3).
template <class T = double>
inline typename si<T>::viscosity pascal_seconds(T v) { return si<T>::viscosity::from_value(v); }
/// A dynamic viscosity given in mPa s (= cP; water at 20 C: about 1).
template <class T = double>
inline typename si<T>::viscosity millipascal_seconds(T v) { return si<T>::viscosity::from_value(v * T(1e-3)); }
/// A plane angle given in degrees, stored in radians.
template <class T = double>
inline typename si<T>::angle degrees(T v) {
  return si<T>::angle::from_value(v * constants<T>::pi / T(180));
}

}  // namespace capillary::units

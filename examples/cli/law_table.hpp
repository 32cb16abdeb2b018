// SPDX-License-Identifier: MIT
/// \file
/// \brief Run-time tables of the force laws and rupture criteria, built from the library's
///        compile-time lists `capillary::all_laws` and `capillary::all_rupture_criteria`.
///
/// A law added to `all_laws` shows up in `capillary force --law` and `capillary laws` with
/// no edit here. Law parameters are the optional members of the law contract
/// (capillary/laws/law_concept.hpp): a law with `lambda` (Eq. 4 minimum-gap coefficient)
/// takes `--lambda`, a law with a `wall` of type `capillary::laws::wall_reading` takes
/// `--wall-reading`; the parameters used are reported (configured_law::parameters).
/// Evaluation is in `capillary::raw<double>` (SI).
#pragma once

#include "diagnostics.hpp"

#include <capillary/errors.hpp>
#include <capillary/laws.hpp>
#include <capillary/validate.hpp>

#include <capillary/constants.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace capillary_cli {

using policy = capillary::raw<double>;
using geometry = capillary::pair_geometry<policy>;
using fluid = capillary::fluid<policy>;

/// Law parameters given on the command line (absent: the law's default).
struct law_options {
  std::optional<double> lambda;
  std::optional<capillary::laws::wall_reading> wall;
};

/// A law with its parameters fixed: force(g, f, V) in N, and the parameters used.
struct configured_law {
  std::string name;
  json parameters = json::object();
  std::function<double(const geometry&, const fluid&, double)> force;
};

/// The numbers of a law's stated validity (its `validity` text), for the CLI's warning when an
/// input is far outside it. Read from the text: "V/R^3 <= 0.1", "V/R^3 in ~[1e-4, 0.1]",
/// "V/R2^3 ..." (R2: the radius of sphere 2), "theta <= 50 deg"; what the text does not state
/// in these forms is not checked (a law's own range checks still apply).
struct law_validity {
  double volume_ratio_min = 0;                                          ///< V/R^3 lower end
  double volume_ratio_max = std::numeric_limits<double>::infinity();  ///< V/R^3 upper end
  bool radius_is_r2 = false;  ///< V/R2^3 (sphere 2) instead of the paper's R (Eq. 3's harmonic mean)
  double theta_max_deg = std::numeric_limits<double>::infinity();  ///< largest contact angle [deg]
  bool stated() const noexcept {
    return volume_ratio_min > 0 || std::isfinite(volume_ratio_max) || std::isfinite(theta_max_deg);
  }
};

/// The validity numbers stated in `text` (see law_validity).
inline law_validity parse_validity(const std::string& text) {
  law_validity v;
  const std::string number = "([0-9.]+(?:e[-+]?[0-9]+)?)";
  std::smatch m;
  if (std::regex_search(text, m, std::regex("V/R(2?)\\^3 <= ~?" + number))) {
    v.radius_is_r2 = m[1] == "2";
    v.volume_ratio_max = std::stod(m[2]);
  } else if (std::regex_search(text, m, std::regex("V/R(2?)\\^3 in ~?\\[" + number + ", " + number + "\\]"))) {
    v.radius_is_r2 = m[1] == "2";
    v.volume_ratio_min = std::stod(m[2]);
    v.volume_ratio_max = std::stod(m[3]);
  }
  if (std::regex_search(text, m, std::regex("theta <=? " + number + " deg"))) v.theta_max_deg = std::stod(m[1]);
  return v;
}

/// "" inside the law's stated validity (or where it states none), else the reason, e.g.
/// "V/R^3 = 0.5 > 0.1, theta = 70 deg > 50 deg". R is the paper's (Eq. 3: the harmonic mean
/// of the radii, 2 r1 for a wall); a V/R2^3 rule is not checked against a wall.
inline std::string outside_validity(const law_validity& v, const geometry& g, const fluid& f, double V) {
  std::string why;
  const auto add = [&why](const std::string& s) { why += (why.empty() ? "" : ", ") + s; };
  if (!(v.radius_is_r2 && g.wall)) {
    const double R = v.radius_is_r2 ? g.r2 : capillary::harmonic_mean_radius(g);
    const double ratio = V / (R * R * R);
    const std::string name = v.radius_is_r2 ? "V/R2^3" : "V/R^3";
    if (ratio > v.volume_ratio_max) add(fmt::format("{} = {:.4g} > {:g}", name, ratio, v.volume_ratio_max));
    if (ratio < v.volume_ratio_min) add(fmt::format("{} = {:.4g} < {:g}", name, ratio, v.volume_ratio_min));
  }
  const double theta_deg = f.contact_angle / capillary::constants<double>::deg;
  if (theta_deg > v.theta_max_deg) add(fmt::format("theta = {:.4g} deg > {:g} deg", theta_deg, v.theta_max_deg));
  return why;
}

/// One row of the law table.
struct law_entry {
  std::string name, citation_key, citation, validity, default_rupture;
  law_validity validity_numbers;  ///< parse_validity(validity)
  json default_parameters = json::object();
  /// Applies the options the law has (warns about those it has not) and validates them.
  std::function<configured_law(const law_options&)> configure;
};

/// One row of the rupture-criterion table: distance(g, f, V) in m.
struct rupture_entry {
  std::string name, citation_key, citation;
  std::function<double(const geometry&, const fluid&, double)> distance;
};

inline const char* to_string(capillary::laws::wall_reading w) {
  return w == capillary::laws::wall_reading::printed ? "printed" : "harmonic";
}
inline capillary::laws::wall_reading wall_reading_from(const std::string& s) {
  if (s == "harmonic") return capillary::laws::wall_reading::harmonic;
  if (s == "printed") return capillary::laws::wall_reading::printed;
  fail("invalid wall-reading = '" + s + "': valid values are harmonic, printed");
}

namespace detail {

/// The parameters of a law object that the CLI knows how to name.
template <class L>
json parameters_of(const L& law) {
  json p = json::object();
  if constexpr (capillary::has_lambda_v<L>) p["lambda"] = double(law.lambda);
  if constexpr (capillary::has_wall_reading_v<L>) p["wall"] = to_string(law.wall);
  return p;
}

/// The law L with the given options applied (warns about those it has not) and validated.
template <class L>
L make_law(const law_options& o) {
  L law{};
  if (o.lambda) {
    if constexpr (capillary::has_lambda_v<L>) {
      capillary::check::non_negative("lambda", *o.lambda);
      law.lambda = *o.lambda;
    } else {
      warn(std::string("law '") + L::name + "' has no parameter lambda; --lambda ignored");
    }
  }
  if (o.wall) {
    if constexpr (capillary::has_wall_reading_v<L>) law.wall = *o.wall;
    else warn(std::string("law '") + L::name + "' has no wall reading; --wall-reading ignored");
  }
  return law;
}

template <class L>
configured_law configure(const law_options& o) {
  const L law = make_law<L>(o);
  configured_law c;
  c.name = L::name;
  c.parameters = parameters_of(law);
  c.force = [law](const geometry& g, const fluid& f, double V) -> double {
    return law.template force<policy>(g, f, V);
  };
  return c;
}

}  // namespace detail

/// The inputs of one force evaluation, as `capillary force` accepts them: the library's
/// validate() plus the CLI's extra rule, gap >= 0. The library accepts overlap (h < 0, Eq. 4
/// then uses h_eff = lambda R), but the CLI evaluates a bridge between separated surfaces, as
/// the CLI issue asks; the force at h < 0 equals the force at h = 0 for the toroidal law anyway.
inline void validate_force_inputs(const geometry& g, const fluid& f, double V) {
  capillary::validate(g, f, V);
  capillary::check::non_negative("gap", g.separation, "m");
}

/// Every law of capillary::all_laws, in list order.
inline const std::vector<law_entry>& law_table() {
  static const std::vector<law_entry> table = [] {
    std::vector<law_entry> t;
    capillary::for_each_type(capillary::all_laws{}, [&t](auto law) {
      using L = decltype(law);
      static_assert(capillary::is_capillary_law_v<L>, "see capillary/laws/law_concept.hpp");
      law_entry e;
      e.name = L::name;
      e.citation_key = L::citation_key;
      e.citation = L::citation;
      e.validity = L::validity;
      e.validity_numbers = parse_validity(e.validity);
      e.default_rupture = L::default_rupture::name;
      e.default_parameters = detail::parameters_of(L{});
      e.configure = &detail::configure<L>;
      t.push_back(std::move(e));
    });
    return t;
  }();
  return table;
}

/// Every criterion of capillary::all_rupture_criteria, in list order.
inline const std::vector<rupture_entry>& rupture_table() {
  static const std::vector<rupture_entry> table = [] {
    std::vector<rupture_entry> t;
    capillary::for_each_type(capillary::all_rupture_criteria{}, [&t](auto crit) {
      using C = decltype(crit);
      static_assert(capillary::is_rupture_criterion_v<C>, "see capillary/laws/law_concept.hpp");
      rupture_entry e;
      e.name = C::name;
      e.citation_key = C::citation_key;
      e.citation = C::citation;
      e.distance = [crit](const geometry& g, const fluid& f, double V) -> double {
        return crit.template distance<policy>(g, f, V);
      };
      t.push_back(std::move(e));
    });
    return t;
  }();
  return table;
}

namespace detail {
template <class Row>
const Row& find_by_name(const std::vector<Row>& table, const std::string& name, const char* parameter) {
  std::string valid;
  for (const Row& r : table) {
    if (r.name == name) return r;
    valid += (valid.empty() ? "" : ", ") + r.name;
  }
  fail(std::string("invalid ") + parameter + " = '" + name + "': valid values are " + valid);
}
}  // namespace detail

/// The law called `name`; bad input (exit 2) naming the valid laws otherwise.
inline const law_entry& find_law(const std::string& name) { return detail::find_by_name(law_table(), name, "law"); }

/// The rupture criterion called `name`; bad input naming the valid ones otherwise.
inline const rupture_entry& find_rupture(const std::string& name) {
  return detail::find_by_name(rupture_table(), name, "rupture");
}

}  // namespace capillary_cli

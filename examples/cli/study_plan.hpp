// SPDX-License-Identifier: MIT
/// \file
/// \brief The plan of `capillary study`: a JSON matrix of `capillary repose` runs, expanded into
///        runs with a stable identity and the key of the settled packing they can share.
///
/// Plan (JSON object):
///   "base":   {OPTION: VALUE, ...}            options of every run
///   "matrix": [{OPTION: [VALUE, ...], ...}]    each entry: every combination of its lists
///   "rows":   [{OPTION: VALUE, ...}]           explicit runs
/// OPTION is a `capillary repose` option without the leading "--" (`w`, `seed`, `gamma`,
/// `r-min`, `preset`, `threads`, ...), VALUE its text as on the command line (`1%`, `20mN/m`;
/// a JSON number is written as it prints, `true` is a flag without a value, `false` leaves the
/// flag out). A run is `base` overlaid with one matrix combination or one row; its options are
/// kept in sorted order, so the same run written twice is one run.
///
/// Identity: the options except those that do not change the result (threads, progress and
/// checkpoint cadence, rendering) name the run's directory. Runs whose options differ only in
/// what acts after the settle (liquid, surface, post-settle friction, lift, rest; see
/// post_settle_options) share one settled packing (hollow_cylinder::start_from_packing).
#pragma once

#include "diagnostics.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace capillary_cli::study {

using options = std::map<std::string, std::string>;  ///< option name (no "--") -> value ("" = flag)

/// Options that never change a run's result.
inline const std::set<std::string>& result_neutral_options() {
  static const std::set<std::string> s{"threads", "progress", "checkpoint-every", "no-render", "frame-every"};
  return s;
}
/// Options read only after the settle: runs differing only in these share a packing.
inline const std::set<std::string>& post_settle_options() {
  static const std::set<std::string> s{"w",           "gamma",        "theta",         "rho-w",
                                       "convention",  "liquid-convention", "no-wall-bridges", "wall-reading", "lambda",
                                       "mu",          "mu-r",         "local-damping", "lift-speed",
                                       "wet-settle",  "rest-max",     "base-radius",   "lift-to-fill-top",
                                       "viscosity",   "viscous-min-gap", "receding-angle", "liquid", "dt-after-settle"};
  return s;
}
/// Options the study sets itself.
inline const std::set<std::string>& reserved_options() {
  static const std::set<std::string> s{"out", "resume", "save-packing", "from-packing", "packing-only", "stop-at-step"};
  return s;
}

struct run {
  options opts;           ///< every option of the run
  std::string id;         ///< directory name: readable and unique
  std::string packing;    ///< key of its settled packing (a directory name)
};

/// 64-bit FNV-1a of a string (stable across builds and platforms).
inline std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

/// "k=v,k=v" of the options not in `drop`, in sorted order.
inline std::string canonical(const options& o, const std::set<std::string>& drop1,
                             const std::set<std::string>& drop2 = {}) {
  std::string s;
  for (const auto& [k, v] : o) {
    if (drop1.count(k) || drop2.count(k)) continue;
    s += (s.empty() ? "" : ",") + k + "=" + v;
  }
  return s;
}

/// A directory name from a canonical string: readable characters kept, the rest '-', cut at
/// 80 characters, and its hash appended so that cut or mapped names stay unique.
inline std::string dir_name(const std::string& canon) {
  std::string s;
  for (const char c : canon) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-';
    s += keep ? c : (c == ',' ? '_' : c == '%' ? 'p' : '-');
  }
  if (s.size() > 80) s.resize(80);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(canon)));
  return (s.empty() ? std::string("default") : s) + "-" + std::string(hex, 8);
}

/// The option value as on the command line: strings as they are, numbers as JSON prints them,
/// true = flag ("").
inline bool option_value(const json& v, const std::string& key, std::string& out) {
  if (v.is_string()) out = v.get<std::string>();
  else if (v.is_number()) out = v.dump();
  else if (v.is_boolean()) {
    if (!v.get<bool>()) return false;
    out.clear();
  } else {
    throw bad_input("plan: option '" + key + "' has a value that is not a string, number or boolean");
  }
  return true;
}

inline void check_key(const std::string& k) {
  if (k.empty() || k.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
    throw bad_input("plan: '" + k + "' is not a capillary repose option name (lower case, without '--')");
  if (reserved_options().count(k)) throw bad_input("plan: option '" + k + "' is set by capillary study itself");
}

inline void overlay(options& o, const json& obj, const std::string& where) {
  if (!obj.is_object()) throw bad_input("plan: " + where + " must be an object of options");
  for (const auto& [k, v] : obj.items()) {
    check_key(k);
    std::string s;
    if (option_value(v, k, s)) o[k] = s;
    else o.erase(k);
  }
}

/// The runs of a plan, in plan order (matrix entries first, their combinations with the last
/// list varying fastest, then rows), duplicates removed.
inline std::vector<run> expand(const json& plan) {
  if (!plan.is_object()) throw bad_input("plan: the top level must be a JSON object");
  for (const auto& [k, v] : plan.items()) {
    (void)v;
    if (k != "base" && k != "matrix" && k != "rows" && k != "description")
      throw bad_input("plan: unknown key '" + k + "' (valid: base, matrix, rows, description)");
  }
  options base;
  if (plan.contains("base")) overlay(base, plan["base"], "base");
  std::vector<options> all;
  if (plan.contains("matrix")) {
    if (!plan["matrix"].is_array()) throw bad_input("plan: matrix must be an array of objects");
    for (const json& m : plan["matrix"]) {
      if (!m.is_object()) throw bad_input("plan: each matrix entry must be an object of lists");
      std::vector<std::pair<std::string, std::vector<json>>> axes;
      for (const auto& [k, v] : m.items()) {
        check_key(k);
        std::vector<json> vals;
        if (v.is_array()) vals.assign(v.begin(), v.end());
        else vals.push_back(v);
        if (vals.empty()) throw bad_input("plan: matrix list '" + k + "' is empty");
        axes.emplace_back(k, std::move(vals));
      }
      std::vector<std::size_t> at(axes.size(), 0);
      for (;;) {
        options o = base;
        for (std::size_t a = 0; a < axes.size(); ++a) {
          std::string s;
          if (option_value(axes[a].second[at[a]], axes[a].first, s)) o[axes[a].first] = s;
          else o.erase(axes[a].first);
        }
        all.push_back(std::move(o));
        std::size_t a = axes.size();
        while (a > 0 && ++at[a - 1] == axes[a - 1].second.size()) at[--a] = 0;
        if (a == 0) break;
      }
    }
  }
  if (plan.contains("rows")) {
    if (!plan["rows"].is_array()) throw bad_input("plan: rows must be an array of objects");
    for (const json& r : plan["rows"]) {
      options o = base;
      overlay(o, r, "each row");
      all.push_back(std::move(o));
    }
  }
  if (all.empty()) throw bad_input("plan: no runs (give a matrix or rows)");
  std::vector<run> runs;
  std::set<std::string> seen;
  for (options& o : all) {
    if (!o.count("w")) throw bad_input("plan: a run has no 'w' (every capillary repose run needs --w)");
    const std::string canon = canonical(o, result_neutral_options());
    if (!seen.insert(canon).second) continue;
    run r;
    r.id = dir_name(canon);
    r.packing = dir_name(canonical(o, result_neutral_options(), post_settle_options()));
    r.opts = std::move(o);
    runs.push_back(std::move(r));
  }
  return runs;
}

/// `capillary repose` arguments of a run's options.
inline std::vector<std::string> repose_args(const options& o, const std::set<std::string>& drop = {}) {
  std::vector<std::string> a;
  for (const auto& [k, v] : o) {
    if (drop.count(k)) continue;
    a.push_back("--" + k);
    if (!v.empty()) a.push_back(v);
  }
  return a;
}

}  // namespace capillary_cli::study

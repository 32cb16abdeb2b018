// SPDX-License-Identifier: MIT
// Generator of include/capillary/laws/exact_table_data.hpp: the dimensionless tables of the
// exact Young-Laplace bridge (capillary::meniscus) behind laws::exact_table. The output is
// checked in, with its provenance in a comment; nothing is read or downloaded at run time.
//
//   exact_table_generate --out FILE [--jobs N]
//                        [--vstar LOG10_MIN,LOG10_MAX,N] [--theta-deg MAX,N] [--gap N]
//                        [--ratio Q_MIN,N] [--quick] [--commit HASH]
//
// --commit names the source commit in the provenance when the program is built from an export
// of that commit (git archive) rather than from a git checkout, whose HEAD it reads otherwise.
// Grid (uniform in the coordinates named; defaults in usage()):
//   geometry g   spheres with q = r_small / r_large on N nodes uniform in sqrt(1 - q) from q = 1
//                down to Q_MIN, then the plate;
//   x            log10 V*, V* = V / R^3 with R = 2 r1 r2 / (r1 + r2) for spheres, R = r1 for
//                the plate (the convention of examples/laws_comparison.cpp);
//   theta        contact angle, the same on both solids, in [0, MAX] deg, nodes uniform in
//                sqrt(theta);
//   v            gap coordinate in [0, 1] (see include/capillary/laws/exact_table.hpp):
//                  b = sqrt(2 V / (pi R_h)),  R_h = 2 r1 r2 / (r1 + r2) (2 r1 for the plate),
//                  W(h) = asinh(h / b),  w = W(h) / W(h_r),  v = 1 - sqrt(1 - w),
//                with h_r the exact rupture distance (meniscus rupture_distance).
// Cost of the default grid: ~64 000 solves and ~2 600 rupture searches, about one minute
// with two threads on the project's 2-core VM (the provenance block records the run).
// Tabulated per node: rupture[g][x][theta] = W(h_r) = asinh(h_r / b) and
// log_force[g][x][theta][v] = ln(F / (2 pi R_h gamma)), F the exact neck force.
// A node whose direct solve fails is retried at h (1 - 1e-9); if it still fails, the last
// node (v = 1, the rupture point) is extrapolated from the four before it (cubic in v) and an
// interior node is interpolated from its neighbours; every such node is listed in the output.
#include <capillary/constants.hpp>
#include <capillary/meniscus/solver.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef CAPILLARY_SOURCE_DIR
#define CAPILLARY_SOURCE_DIR "."
#endif

namespace {

namespace m = capillary::meniscus;
constexpr double pi = capillary::constants<double>::pi;

struct grid {
  double x_min = -4.25, x_max = -0.75;  // log10 V*
  int n_x = 15;
  double theta_max_deg = 60;
  int n_theta = 17;
  int n_v = 25;
  double q_min = 0.8;
  int n_q = 9;
  int geometries() const { return n_q + 1; }
  double x(int i) const { return x_min + (x_max - x_min) * i / (n_x - 1); }
  /// theta nodes are uniform in sqrt(theta): near theta = 0 the rupture distance grows like
  /// theta^(3/2) (not smooth in theta, smooth in sqrt(theta)).
  double theta(int i) const {
    const double tau = double(i) / (n_theta - 1);
    return theta_max_deg * pi / 180 * tau * tau;
  }
  double v(int i) const { return double(i) / (n_v - 1); }
  /// Sphere nodes are uniform in sigma = sqrt(1 - q), g = 0 is q = 1 (equal spheres): the
  /// rupture distance has a square-root cusp at q = 1 for larger angles (the fold of
  /// near-symmetric bridges approaches the symmetric branch point), smooth in sigma.
  double q(int g) const {
    const double sigma = n_q == 1 ? 0.0 : std::sqrt(1 - q_min) * g / (n_q - 1);
    return 1 - sigma * sigma;
  }
  bool wall(int g) const { return g == n_q; }
};

struct node_note {
  int g, ix, it, iv;
  std::string what;
};

struct task_result {
  double W_r = NAN;
  std::vector<double> log_force;
  std::vector<node_note> notes;
  int solves = 0, integrations = 0;
  double rupture_ms = 0, solve_ms = 0, max_first_integral = 0;
  std::string error;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// One (geometry, x, theta) node line: the rupture search, then the solves along v.
task_result run_task(m::young_laplace_solver& solver, const grid& G, int g, int ix, int it) {
  task_result r;
  m::problem p;
  p.wall = G.wall(g);
  // Sphere 1 is the smaller one (r1 = 1); sphere 2 has radius 1/q.
  p.radius_ratio = p.wall ? 1.0 : 1.0 / G.q(g);
  const double R_h = p.wall ? 2.0 : 2 * p.radius_ratio / (1 + p.radius_ratio);
  const double R_v = p.wall ? 1.0 : R_h;
  p.volume = std::pow(10.0, G.x(ix)) * R_v * R_v * R_v;
  p.theta1 = p.theta2 = G.theta(it);
  const double b = std::sqrt(2 * p.volume / (pi * R_h));

  auto t0 = std::chrono::steady_clock::now();
  m::status st = m::status::invalid_input;
  std::string msg;
  const double h_r = solver.rupture_distance(p, &st, &msg);
  r.rupture_ms = ms_since(t0);
  r.integrations += solver.integrations();
  if (st != m::status::success || !(h_r > 0)) {
    std::ostringstream os;
    os << "rupture failed at g=" << g << " log10V*=" << G.x(ix) << " theta=" << G.theta(it) << ": "
       << m::to_string(st) << " " << msg;
    r.error = os.str();
    return r;
  }
  r.W_r = std::asinh(h_r / b);
  r.log_force.assign(G.n_v, NAN);
  std::vector<bool> ok(G.n_v, false);
  t0 = std::chrono::steady_clock::now();
  for (int iv = 0; iv < G.n_v; ++iv) {
    const double v = G.v(iv);
    const double w = 1 - (1 - v) * (1 - v);
    const double h = iv == G.n_v - 1 ? h_r : b * std::sinh(w * r.W_r);
    for (double f : {1.0, 1 - 1e-9}) {
      p.gap = h * f;
      const m::solution s = solver.solve(p);
      ++r.solves;
      r.integrations += s.integrations;
      if (s.state == m::status::success && s.force > 0) {
        r.log_force[iv] = std::log(s.force / (2 * pi * R_h));
        ok[iv] = true;
        r.max_first_integral =
            std::max(r.max_first_integral, std::abs(s.force_contact_line / s.force - 1));
        break;
      }
    }
  }
  r.solve_ms = ms_since(t0);
  // Fill failed nodes (listed): the rupture node by cubic extrapolation, others by the cubic
  // through the nearest good neighbours.
  const int n = G.n_v;
  for (int iv = 0; iv < n; ++iv) {
    if (ok[iv]) continue;
    std::vector<int> near;
    for (int d = 1; d < n && near.size() < 4; ++d) {
      if (iv - d >= 0 && ok[iv - d]) near.push_back(iv - d);
      if (near.size() < 4 && iv + d < n && ok[iv + d]) near.push_back(iv + d);
    }
    if (near.size() < 4) {
      r.error = "too few good nodes along v to fill failed ones";
      return r;
    }
    double y = 0;  // Lagrange through the four nearest good nodes
    for (int a = 0; a < 4; ++a) {
      double l = 1;
      for (int c = 0; c < 4; ++c)
        if (c != a) l *= double(iv - near[c]) / double(near[a] - near[c]);
      y += l * r.log_force[near[a]];
    }
    r.log_force[iv] = y;
    std::ostringstream os;
    os << (iv == n - 1 ? "extrapolated (solve failed at rupture)" : "interpolated (solve failed)");
    r.notes.push_back({g, ix, it, iv, os.str()});
  }
  return r;
}

std::string shell(const std::string& cmd) {
  std::string out;
  if (FILE* f = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, f)) out += buf;
    pclose(f);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

void usage(const char* argv0) {
  std::cerr << "usage: " << argv0
            << " --out FILE [--jobs N] [--vstar LOG10_MIN,LOG10_MAX,N] [--theta-deg MAX,N] [--gap N]"
               " [--ratio Q_MIN,N] [--quick] [--commit HASH]\n"
               "defaults: --vstar -4.25,-0.75,15 --theta-deg 60,17 --gap 25 --ratio 0.8,9\n"
               "--quick: --vstar -4,-1,4 --theta-deg 30,4 --gap 17 --ratio 0.8,3 (pipeline tests)\n";
}

bool parse_list(const std::string& s, std::vector<double>& out) {
  out.clear();
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end) return false;
    out.push_back(v);
  }
  return true;
}

void write_array(std::ostream& os, const char* name, const std::vector<double>& a, int per_line, int digits) {
  os << "inline constexpr double " << name << "[" << a.size() << "] = {\n";
  char buf[40];
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i % std::size_t(per_line) == 0) os << "   ";
    std::snprintf(buf, sizeof buf, " %.*g,", digits, a[i]);
    os << buf;
    if (i % std::size_t(per_line) == std::size_t(per_line) - 1 || i + 1 == a.size()) os << "\n";
  }
  os << "};\n";
}

}  // namespace

int main(int argc, char** argv) {
  grid G;
  std::string out_path, commit_override;
  unsigned jobs = 1;
  std::string command = "examples/exact_table_generate";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::vector<double> l;
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--out") out_path = next();
    else if (a == "--commit") commit_override = next();
    else if (a == "--jobs") jobs = unsigned(std::max(1, std::atoi(next().c_str())));
    else if (a == "--vstar" && parse_list(next(), l) && l.size() == 3) {
      G.x_min = l[0]; G.x_max = l[1]; G.n_x = int(l[2]);
    } else if (a == "--theta-deg" && parse_list(next(), l) && l.size() == 2) {
      G.theta_max_deg = l[0]; G.n_theta = int(l[1]);
    } else if (a == "--gap" && parse_list(next(), l) && l.size() == 1) {
      G.n_v = int(l[0]);
    } else if (a == "--ratio" && parse_list(next(), l) && l.size() == 2) {
      G.q_min = l[0]; G.n_q = int(l[1]);
    } else if (a == "--quick") {
      G.x_min = -4; G.x_max = -1; G.n_x = 4; G.theta_max_deg = 30; G.n_theta = 4; G.n_v = 17;
      G.q_min = 0.8; G.n_q = 3;
    } else {
      usage(argv[0]);
      return 2;
    }
  }
  if (out_path.empty() || G.n_x < 4 || G.n_theta < 4 || G.n_v < 5 || G.n_q < 2 || !(G.x_max > G.x_min) ||
      !(G.theta_max_deg > 0 && G.theta_max_deg < 90) || !(G.q_min > 0 && G.q_min <= 1) ||
      !(G.q_min < 1)) {
    usage(argv[0]);
    return 2;
  }

  const int n_tasks = G.geometries() * G.n_x * G.n_theta;
  std::vector<task_result> results(n_tasks);
  std::atomic<int> next_task{0}, done{0};
  std::mutex log_mutex;
  const auto t_start = std::chrono::steady_clock::now();
  m::options opt;
  opt.keep_profile = false;
  // A regular solve takes 30-100 profile integrations; one that fails (at or next to the
  // fold) can spend the default budget of 20000 first. 2000 makes failing nodes cheap.
  opt.max_integrations = 2000;
  auto worker = [&]() {
    m::young_laplace_solver solver(opt);
    for (int k; (k = next_task++) < n_tasks;) {
      const int g = k / (G.n_x * G.n_theta), ix = (k / G.n_theta) % G.n_x, it = k % G.n_theta;
      results[k] = run_task(solver, G, g, ix, it);
      const int d = ++done;
      std::lock_guard<std::mutex> lock(log_mutex);
      std::fprintf(stderr, "[%d/%d] g=%d log10V*=%.3f theta=%.1f deg: W_r=%.6g rupture %.0f ms, %d solves %.0f ms%s%s\n",
                   d, n_tasks, g, G.x(ix), G.theta(it) * 180 / pi, results[k].W_r, results[k].rupture_ms,
                   results[k].solves, results[k].solve_ms, results[k].notes.empty() ? "" : ", filled nodes",
                   results[k].error.empty() ? "" : (" ERROR " + results[k].error).c_str());
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  const double total_s = ms_since(t_start) / 1000;

  // Where the force decreases along v on every node line, the kernel's interpolation is
  // monotone in the gap too. The exact force has a maximum at a finite gap for large volumes
  // and angles (V* >~ 0.05, theta >~ 50 deg); such node lines are listed in the output.
  std::vector<std::string> nonmonotone;
  for (int k = 0; k < n_tasks; ++k) {
    const auto& y = results[k].log_force;
    for (std::size_t iv = 1; iv < y.size(); ++iv)
      if (!(y[iv] < y[iv - 1])) {
        std::ostringstream os;
        os << "g=" << k / (G.n_x * G.n_theta) << " ix=" << (k / G.n_theta) % G.n_x << " itheta=" << k % G.n_theta
           << " iv=" << iv << ": ln F/(2 pi R_h gamma) " << y[iv] << " >= " << y[iv - 1] << " at iv-1";
        nonmonotone.push_back(os.str());
      }
  }
  std::vector<double> rupture, log_force;
  std::vector<node_note> notes;
  long solves = 0, integrations = 0;
  double rupture_ms = 0, solve_ms = 0, first_integral = 0;
  for (const task_result& r : results) {
    if (!r.error.empty()) {
      std::cerr << "exact_table_generate: " << r.error << "\n";
      return 1;
    }
    rupture.push_back(r.W_r);
    log_force.insert(log_force.end(), r.log_force.begin(), r.log_force.end());
    notes.insert(notes.end(), r.notes.begin(), r.notes.end());
    solves += r.solves;
    integrations += r.integrations;
    rupture_ms += r.rupture_ms;
    solve_ms += r.solve_ms;
    first_integral = std::max(first_integral, r.max_first_integral);
  }

  const std::string src = CAPILLARY_SOURCE_DIR;
  std::string commit = commit_override.empty() ? shell("git -C '" + src + "' rev-parse HEAD 2>/dev/null") : commit_override;
  if (commit.empty()) commit = "unknown";
  const std::string dirty =
      commit_override.empty() ? shell("git -C '" + src + "' status --porcelain -- include/capillary/meniscus 2>/dev/null") : "";
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));

  std::ofstream os(out_path);
  if (!os) {
    std::cerr << "exact_table_generate: cannot write " << out_path << "\n";
    return 1;
  }
  os << "// SPDX-License-Identifier: MIT\n"
        "/// \\file\n"
        "/// \\brief GENERATED tables of the exact Young-Laplace bridge for laws::exact_table (do not edit;\n"
        "///        regenerate with the command below). Meaning of every array: laws/exact_table.hpp.\n"
        "///\n"
        "/// Provenance\n"
        "///   generator: examples/exact_table_generate.cpp (target exact_table_generate)\n"
        "///   command:   " << command << "\n"
        "///   date:      " << date << "\n"
        "///   commit:    " << commit << (dirty.empty() ? "" : " (include/capillary/meniscus modified in the working tree)") << "\n"
        "///   solver:    capillary::meniscus::young_laplace_solver, default options except keep_profile = false\n"
        "///              and max_integrations = 2000\n"
        "///              (rk8pd, ode_eps_rel " << opt.ode_eps_rel << ", ode_eps_abs " << opt.ode_eps_abs << ",\n"
        "///              max_integrations " << opt.max_integrations << "); force = neck force; rupture = rupture_distance\n"
        "///   grid:      q = r_small/r_large: " << G.n_q << " nodes uniform in sqrt(1 - q), q in [" << G.q_min << ", 1], then the plate;\n"
        "///              log10 V*: " << G.n_x << " nodes in [" << G.x_min << ", " << G.x_max << "]; theta: " << G.n_theta
     << " nodes uniform in sqrt(theta), theta in [0, " << G.theta_max_deg << "] deg;\n"
        "///              v: " << G.n_v << " nodes in [0, 1]\n"
        "///   cost:      " << solves << " direct solves (" << solve_ms / 1000 << " s), " << n_tasks << " rupture searches ("
     << rupture_ms / 1000 << " s), " << integrations << " profile integrations; wall " << total_s << " s with " << jobs
     << " thread(s)\n"
        "///   quality:   max |F_contact_line / F_neck - 1| over all nodes " << first_integral << "\n"
        "///   filled:    " << notes.size() << " node(s) not solved directly" << (notes.empty() ? "" : ":") << "\n";
  for (const node_note& n : notes)
    os << "///              g=" << n.g << " ix=" << n.ix << " itheta=" << n.it << " iv=" << n.iv << ": " << n.what << "\n";
  os << "///   monotone:  " << (nonmonotone.empty() ? "the force decreases along v on every node line"
                                                : "the force increases with the gap at these nodes (the exact solution):")
     << "\n";
  for (const std::string& n : nonmonotone) os << "///              " << n << "\n";
  os << "#pragma once\n\n"
        "#include <capillary/require_cxx17.hpp>\n\n"
        "namespace capillary::laws::exact_table_data {\n\n";
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "inline constexpr int n_ratio = %d;  ///< sphere-sphere nodes g = 0 .. n_ratio - 1; g = n_ratio: the plate\n"
                "/// q = r_small / r_large of node g: 1 - sigma_g^2, sigma_g uniform from 0 (g = 0) to sqrt(1 - ratio_min)\n"
                "inline constexpr double ratio_min = %.17g;\n"
                "inline constexpr int n_vstar = %d;\n"
                "inline constexpr double log10_vstar_min = %.17g, log10_vstar_max = %.17g;\n"
                "inline constexpr int n_theta = %d;\n"
                "inline constexpr double theta_max = %.17g;  ///< rad (%g deg); nodes uniform in sqrt(theta), [0, theta_max]\n"
                "inline constexpr int n_gap = %d;              ///< v nodes uniform in [0, 1]\n"
                "inline constexpr int filled_nodes = %d;        ///< nodes not solved directly (see the provenance)\n\n",
                G.n_q, G.q_min, G.n_x, G.x_min, G.x_max, G.n_theta, G.theta_max_deg * pi / 180, G.theta_max_deg, G.n_v,
                int(notes.size()));
  os << buf;
  os << "/// rupture[(g * n_vstar + ix) * n_theta + itheta] = asinh(h_r / b)\n";
  write_array(os, "rupture", rupture, 6, 10);
  os << "\n/// log_force[((g * n_vstar + ix) * n_theta + itheta) * n_gap + iv] = ln(F / (2 pi R_h gamma))\n";
  write_array(os, "log_force", log_force, 8, 7);
  os << "\n}  // namespace capillary::laws::exact_table_data\n";
  std::fprintf(stderr, "exact_table_generate: wrote %s (%d rupture searches, %ld solves, %zu filled nodes, %.0f s)\n",
               out_path.c_str(), n_tasks, solves, notes.size(), total_s);
  for (const std::string& n : nonmonotone) std::fprintf(stderr, "exact_table_generate: force increasing %s\n", n.c_str());
  return 0;
}

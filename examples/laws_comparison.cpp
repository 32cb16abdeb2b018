// SPDX-License-Identifier: MIT
// Accuracy of every capillary force law against the exact Young-Laplace bridge
// (capillary::meniscus), over a fixed grid, written as CSV for scripts/plot_laws_comparison.py
// (which makes docs/laws-comparison.md and docs/figures/laws-*.png). Driver:
// scripts/laws_comparison.sh. Not part of the test suite (it takes minutes).
//
//   laws_comparison --out DIR [--jobs N] [--per-decade N] [--thetas 0,10,...] [--quick]
//
// Grid (all dimensionless, r1 = 1, gamma = 1, the same contact angle on both solids):
//   geometry   spheres with r2/r1 = 1, spheres with r2/r1 = 1.25, sphere-plate;
//   V*         V/R^3, R = 2 r1 r2/(r1 + r2) (the laws' Derjaguin radius) for spheres and
//              R = r1 (the particle radius) for the plate; log-spaced in [1e-4, 0.1]
//              (--per-decade values per decade, default 4; --quick: 1);
//   theta      --thetas, default 0, 10, 20, 30, 40, 50 deg (--quick: 0, 40);
//   gap        h = f * h_rup with h_rup the exact rupture distance of that (geometry, V*, theta)
//              and f in {0, 0.01, 0.025, 0.05, 0.1, 0.15, ..., 0.95, 0.99} (23 values).
// Files written to DIR:
//   laws.csv     one row per law variant: column name, law name, parameters, citation, validity
//   grid.csv     one row per grid point: exact force (neck and contact line), status, timing,
//                every law variant's force and, for laws that declare one, max_gap
//   rupture.csv  one row per (geometry, theta, V*): exact rupture distance and every rupture
//                criterion of all_rupture_criteria, plus timing
//   run.csv      totals: number of solves, failures, time per exact solve and per rupture search
#include <capillary/constants.hpp>
#include <capillary/laws.hpp>
#include <capillary/meniscus/solver.hpp>
#include <capillary/units.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

namespace m = capillary::meniscus;
namespace laws = capillary::laws;
using U = capillary::raw<double>;
using geom_t = capillary::pair_geometry<U>;
using fluid_t = capillary::fluid<U>;

constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

struct geometry_case {
  const char* name;
  bool wall;
  double ratio;  // r2 / r1 (1 for the plate, unused)
  /// R used in V* = V / R^3.
  double vstar_radius() const { return wall ? 1.0 : 2 * ratio / (1 + ratio); }
  geom_t at(double h) const { return wall ? geom_t::sphere_wall(1.0, h) : geom_t::spheres(1.0, ratio, h); }
};

/// One column of the comparison: a law with fixed parameters.
struct variant {
  std::string column;  // CSV column / plot label key
  std::string law;     // Law::name
  std::string params;  // human-readable parameters
  std::string citation;
  std::string validity;
  std::function<double(const geom_t&, const fluid_t&, double)> force;
  std::function<double(const geom_t&, const fluid_t&, double)> max_gap;  // empty: none
};

template <class Law>
variant make_variant(std::string column, std::string params, Law law) {
  variant v;
  v.column = std::move(column);
  v.law = Law::name;
  v.params = std::move(params);
  v.citation = Law::citation;
  v.validity = Law::validity;
  v.force = [law](const geom_t& g, const fluid_t& f, double V) { return law.template force<U>(g, f, V); };
  if constexpr (capillary::has_max_gap_v<Law, U>)
    v.max_gap = [law](const geom_t& g, const fluid_t& f, double V) { return law.template max_gap<U>(g, f, V); };
  return v;
}

/// Every law of all_laws with its default parameters, except: toroidal is compared with
/// lambda = 0 (the exact bridge has no minimum gap) in both wall readings, and also with its
/// default lambda = 0.1 (the paper's model); mikami also with the decimal-log reading.
std::vector<variant> variants() {
  std::vector<variant> out;
  capillary::for_each_type(capillary::all_laws{}, [&](auto law) {
    using Law = decltype(law);
    if constexpr (std::is_same_v<Law, laws::toroidal>) {
      out.push_back(make_variant("toroidal", "lambda=0, wall_reading::harmonic",
                                 laws::toroidal{0.0, laws::wall_reading::harmonic}));
      out.push_back(make_variant("toroidal_printed", "lambda=0, wall_reading::printed",
                                 laws::toroidal{0.0, laws::wall_reading::printed}));
      out.push_back(make_variant("toroidal_lambda0.1", "lambda=0.1 (default), wall_reading::harmonic",
                                 laws::toroidal{0.1, laws::wall_reading::harmonic}));
      out.push_back(make_variant("toroidal_lambda0.1_printed", "lambda=0.1, wall_reading::printed",
                                 laws::toroidal{0.1, laws::wall_reading::printed}));
    } else if constexpr (std::is_same_v<Law, laws::mikami>) {
      out.push_back(make_variant("mikami", "log_base::natural (default, as printed)", law));
      laws::mikami dec;
      dec.logarithm = laws::log_base::decimal;
      out.push_back(make_variant("mikami_log10", "log_base::decimal (Soulie's reading)", dec));
    } else {
      out.push_back(make_variant(Law::name, "defaults", law));
    }
  });
  return out;
}

struct criterion {
  std::string name;
  std::function<double(const geom_t&, const fluid_t&, double)> distance;
};
std::vector<criterion> criteria() {
  std::vector<criterion> out;
  capillary::for_each_type(capillary::all_rupture_criteria{}, [&](auto c) {
    using C = decltype(c);
    out.push_back({C::name, [c](const geom_t& g, const fluid_t& f, double V) { return c.template distance<U>(g, f, V); }});
  });
  return out;
}

/// One (geometry, theta, V*) task: a rupture search and the solves along the gap axis.
struct task {
  int geometry = 0;
  double theta_deg = 0, vstar = 0;
  // results
  m::status rupture_state = m::status::invalid_input;
  std::string rupture_message;
  double rupture = NAN;  // h_rup / r1
  double rupture_ms = NAN;
  int rupture_integrations = 0;
  struct point {
    double frac, gap;
    m::status state;
    std::string message;
    double force, force_cl, ms;
    int integrations;
  };
  std::vector<point> points;
};

double elapsed_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void run_task(m::young_laplace_solver& solver, const geometry_case& gc, const std::vector<double>& fracs, task& t) {
  m::problem p;
  p.wall = gc.wall;
  p.radius_ratio = gc.ratio;
  const double R = gc.vstar_radius();
  p.volume = t.vstar * R * R * R;
  p.theta1 = p.theta2 = t.theta_deg * deg;
  auto t0 = std::chrono::steady_clock::now();
  t.rupture = solver.rupture_distance(p, &t.rupture_state, &t.rupture_message);
  t.rupture_ms = elapsed_ms(t0);
  t.rupture_integrations = solver.integrations();
  if (t.rupture_state != m::status::success || !(t.rupture > 0)) return;
  for (double f : fracs) {
    p.gap = f * t.rupture;
    t0 = std::chrono::steady_clock::now();
    const m::solution s = solver.solve(p);
    const double ms = elapsed_ms(t0);
    t.points.push_back({f, p.gap, s.state, s.message, s.force, s.force_contact_line, ms, s.integrations});
  }
}

const char* status_name(m::status s) {
  switch (s) {
    case m::status::success: return "success";
    case m::status::no_solution: return "no_solution";
    case m::status::no_convergence: return "no_convergence";
    case m::status::invalid_input: return "invalid_input";
  }
  return "unknown";
}

std::string csv_quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += c;
  }
  return o + "\"";
}

std::string num(double v) {
  if (!std::isfinite(v)) return "nan";
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

int usage(const char* argv0) {
  std::cerr << "usage: " << argv0 << " --out DIR [--jobs N] [--per-decade N] [--thetas a,b,...] [--quick]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  unsigned jobs = 2;
  bool quick = false;
  int per_decade = 4;
  std::vector<double> thetas = {0, 10, 20, 30, 40, 50};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--per-decade" && i + 1 < argc) per_decade = std::max(1, std::atoi(argv[++i]));
    else if (a == "--thetas" && i + 1 < argc) {
      thetas.clear();
      std::stringstream ss(argv[++i]);
      for (std::string item; std::getline(ss, item, ',');) thetas.push_back(std::atof(item.c_str()));
    }
    else if (a == "--jobs" && i + 1 < argc) jobs = unsigned(std::max(1, std::atoi(argv[++i])));
    else if (a == "--quick") quick = true;
    else return usage(argv[0]);
  }
  if (out_dir.empty()) return usage(argv[0]);
  std::filesystem::create_directories(out_dir);

  const std::vector<geometry_case> geometries = {
      {"spheres_1", false, 1.0}, {"spheres_1.25", false, 1.25}, {"plate", true, 1.0}};
  if (quick) {
    thetas = {0, 40};
    per_decade = 1;
  }
  std::vector<double> vstars;
  for (int k = 0; k <= 3 * per_decade; ++k) vstars.push_back(1e-4 * std::pow(10.0, double(k) / per_decade));
  std::vector<double> fracs = {0, 0.01, 0.025, 0.05};
  for (int k = 2; k <= 19; ++k) fracs.push_back(0.05 * k);
  fracs.push_back(0.99);

  std::vector<task> tasks;
  for (int g = 0; g < int(geometries.size()); ++g)
    for (double th : thetas)
      for (double vs : vstars) {
        task t;
        t.geometry = g;
        t.theta_deg = th;
        t.vstar = vs;
        tasks.push_back(t);
      }
  // theta = 0 and 40 deg first (the force-vs-gap panels), then 20, 50, 10, 30: a run cut short
  // still covers the figures.
  const auto priority = [](double th) {
    const double order[] = {0, 40, 20, 50, 10, 30};
    for (int i = 0; i < 6; ++i)
      if (th == order[i]) return i;
    return 6;
  };
  std::stable_sort(tasks.begin(), tasks.end(),
                   [&](const task& a, const task& b) { return priority(a.theta_deg) < priority(b.theta_deg); });

  const std::vector<variant> vs = variants();
  const std::vector<criterion> cs = criteria();
  const std::filesystem::path dir(out_dir);
  {
    std::ofstream f(dir / "laws.csv");
    f << "column,law,params,citation,validity\n";
    for (const variant& v : vs)
      f << v.column << ',' << v.law << ',' << csv_quote(v.params) << ',' << csv_quote(v.citation) << ','
        << csv_quote(v.validity) << '\n';
  }

  // Rows are written (and flushed) as each task finishes, so an interrupted run leaves usable
  // partial CSVs; the row order depends on the thread schedule (the plot script does not care).
  std::ofstream rup(dir / "rupture.csv");
  rup << "geometry,wall,ratio,theta_deg,vstar,volume,status,message,rupture_exact,ms,integrations";
  for (const criterion& c : cs) rup << ',' << c.name;
  rup << '\n';
  std::ofstream grid(dir / "grid.csv");
  grid << "geometry,wall,ratio,theta_deg,vstar,volume,rupture_exact,frac,gap,status,force_exact,"
          "force_exact_contact_line,ms,integrations";
  for (const variant& v : vs) grid << ',' << v.column;
  for (const variant& v : vs)
    if (v.max_gap) grid << ",max_gap_" << v.column;
  grid << '\n';

  std::mutex out_mutex;
  std::size_t n_solves = 0, n_fail = 0, n_rup_fail = 0, n_done = 0;
  double solve_ms = 0, rupture_ms = 0, max_solve_ms = 0, max_rupture_ms = 0;
  const auto t_start = std::chrono::steady_clock::now();
  auto write_task = [&](const task& t) {
    const geometry_case& gc = geometries[t.geometry];
    const double R = gc.vstar_radius();
    const double V = t.vstar * R * R * R;
    const fluid_t fl{1.0, t.theta_deg * deg};
    rup << gc.name << ',' << gc.wall << ',' << gc.ratio << ',' << t.theta_deg << ',' << num(t.vstar) << ','
        << num(V) << ',' << status_name(t.rupture_state) << ',' << csv_quote(t.rupture_message) << ','
        << num(t.rupture) << ',' << num(t.rupture_ms) << ',' << t.rupture_integrations;
    for (const criterion& c : cs) rup << ',' << num(c.distance(gc.at(0.0), fl, V));
    rup << std::endl;
    rupture_ms += t.rupture_ms;
    max_rupture_ms = std::max(max_rupture_ms, t.rupture_ms);
    if (t.rupture_state != m::status::success) ++n_rup_fail;
    for (const task::point& p : t.points) {
      grid << gc.name << ',' << gc.wall << ',' << gc.ratio << ',' << t.theta_deg << ',' << num(t.vstar) << ','
           << num(V) << ',' << num(t.rupture) << ',' << p.frac << ',' << num(p.gap) << ',' << status_name(p.state)
           << ',' << num(p.force) << ',' << num(p.force_cl) << ',' << num(p.ms) << ',' << p.integrations;
      const geom_t g = gc.at(p.gap);
      for (const variant& v : vs) grid << ',' << num(v.force(g, fl, V));
      for (const variant& v : vs)
        if (v.max_gap) grid << ',' << num(v.max_gap(g, fl, V));
      grid << '\n';
      ++n_solves;
      solve_ms += p.ms;
      max_solve_ms = std::max(max_solve_ms, p.ms);
      if (p.state != m::status::success) ++n_fail;
    }
    grid.flush();
    ++n_done;
    std::fprintf(stderr, "laws_comparison: %zu/%zu tasks (%s theta %g V* %g: rupture %.1f s), %.0f s\n", n_done,
                 tasks.size(), gc.name, t.theta_deg, t.vstar, t.rupture_ms / 1e3, elapsed_ms(t_start) / 1e3);
  };

  // A shared counter hands the tasks out to the threads (one solver each).
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    m::options o;
    o.keep_profile = false;
    m::young_laplace_solver solver(o);
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= tasks.size()) return;
      task& t = tasks[k];
      run_task(solver, geometries[t.geometry], fracs, t);
      const std::lock_guard<std::mutex> lock(out_mutex);
      write_task(t);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (std::thread& th : pool) th.join();
  const double wall_s = elapsed_ms(t_start) / 1e3;
  {
    std::ofstream f(dir / "run.csv");
    f << "key,value\n";
    f << "tasks," << tasks.size() << '\n';
    f << "jobs," << jobs << '\n';
    f << "wall_seconds," << num(wall_s) << '\n';
    f << "rupture_searches," << tasks.size() << '\n';
    f << "rupture_failures," << n_rup_fail << '\n';
    f << "rupture_mean_ms," << num(rupture_ms / double(tasks.size())) << '\n';
    f << "rupture_max_ms," << num(max_rupture_ms) << '\n';
    f << "solves," << n_solves << '\n';
    f << "solve_failures," << n_fail << '\n';
    f << "solve_mean_ms," << num(n_solves ? solve_ms / double(n_solves) : NAN) << '\n';
    f << "solve_max_ms," << num(max_solve_ms) << '\n';
    f << "per_decade," << per_decade << '\n';
    f << "quick," << (quick ? 1 : 0) << '\n';
  }
  std::fprintf(stderr,
               "laws_comparison: %zu rupture searches (%zu failed, mean %.1f ms), %zu solves (%zu failed, mean %.2f ms), "
               "%.0f s wall on %u threads; CSV in %s\n",
               tasks.size(), n_rup_fail, rupture_ms / double(tasks.size()), n_solves, n_fail,
               n_solves ? solve_ms / double(n_solves) : 0.0, wall_s, jobs, out_dir.c_str());
  return 0;
}

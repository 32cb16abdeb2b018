// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary bench-dem`: the LAMMPS packed-bed workload (bench/lammps/) run
///        with capillary::dem, timed the same way (warm-up, then a timed loop), one JSON object.
///
/// Model mapping (docs/dem.md, "Benchmark setup"): LAMMPS' hooke / linear_history /
/// rolling sds coefficients are mapped onto rrlinear: E* = 2 kn / (pi R) so that the
/// deformability kn of a particle pair equals 1800 N/m, kappa* = kn/kt = 3.5, mu = 0.25,
/// mu_r = 0.24, rolling stiffness factor k_roll/kt so that the torque stiffness equals
/// k_roll R_eff^2, critical-damping ratios that give gamma_n = 0.05 and gamma_t = 0.025
/// kg/s for a particle pair, dp_mode 0 (unclipped, as LAMMPS). Differences: walls (kn is
/// pi E* R = 2x the pair value, damping by ratio), no rolling dashpot, contact lever arm
/// R - delta/2. With --w > 0 the toroidal law + Lian rupture add bridges at contacts.
///
/// Paired mode: `--w 0,0.01` and/or `--threads 1,2` time every combination in the same
/// process, the timed steps cut into `--segments` blocks run in turn (order reversed every
/// other round), so that the ratios between configurations are measured seconds apart on a
/// host whose speed drifts by tens of per cent over minutes. One system per (water content,
/// balance); its thread counts take turns on it (the step is bitwise the same for any thread
/// count).
/// One-thread configurations run segment k pinned to CPU k mod (CPUs available), all of them
/// on the same CPU within a round: the vCPUs of a virtual machine can run the same code at
/// different rates at the same moment (docs/dem.md, "Determinism and parallelism"), so a
/// one-thread rate is reported per CPU and a two-thread rate can be set against the sum of
/// the two (parallel efficiency).
#include "command.hpp"
#include "lammps_data.hpp"

#include <capillary/dem/system.hpp>
#include <capillary/errors.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

namespace cli_bench_dem {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

namespace cli = capillary_cli;
using sys_t = capillary::dem::system<double>;

struct options {
  std::string bed;  // required: bench/lammps/make_bed.sh FILE makes it
  long steps = 20000;
  long warmup = 2000;
  std::vector<int> threads{0};
  std::vector<double> w{0.0};
  long segments = 0;  // 0: 1 for a single configuration, 10 for several
  std::vector<int> balance{1};
};

using bead = cli::lammps_bead;

/// Reads a LAMMPS data file (lammps_data.hpp), plain or gzip (through `gzip -dc`).
std::vector<bead> read_bed(const std::string& path) {
  { std::ifstream probe(path); if (!probe) cli::fail("cannot open --bed " + path); }
  std::string text;
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  if (gz) {
    const std::string cmd = "gzip -dc '" + path + "'";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) cli::fail("cannot run gzip for " + path);
    char buf[1 << 16];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
    if (pclose(p) != 0) cli::fail("gzip -dc failed on " + path);
  } else {
    std::ifstream f(path);
    std::ostringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  return cli::parse_lammps_data(text, path);
}

/// Whole-machine busy and total jiffies from /proc/stat.
std::pair<double, double> cpu_sample() {
  std::ifstream f("/proc/stat");
  std::string cpu;
  double u = 0, n = 0, s = 0, idle = 0, iow = 0, irq = 0, sirq = 0, st = 0;
  f >> cpu >> u >> n >> s >> idle >> iow >> irq >> sirq >> st;
  const double busy = u + n + s + irq + sirq + st;
  return {busy, busy + idle + iow};
}

double process_cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/// The bench system: the bed with the LAMMPS workload's model (see the file comment), water content w.
std::unique_ptr<sys_t> make_system(const std::vector<bead>& beads, double w, bool balance) {
  // LAMMPS workload (README): kn = 1800 N/m, kt = 514.2857 N/m, gamma_n = 0.05 kg/s,
  // gamma_t = 0.025 kg/s, mu = 0.25, k_roll = 233.28 N/m, mu_roll = 0.24, dt = 1e-5 s.
  const double R = 0.5 * beads.front().d, rho = beads.front().rho;
  const double pi = capillary::constants<double>::pi;
  const double m = 4.0 / 3.0 * pi * R * R * R * rho, mc = 0.5 * m;
  const double kn = 1800.0, kt = 514.2857, gn = 0.05, gt = 0.025, k_roll = 233.28;
  capillary::dem::contact_params c;
  c.emod = 2.0 * kn / (pi * R);  // pi E* min(R)^2 / (2R) = kn
  c.kratio = kn / kt;
  c.fric = 0.25;
  c.rr_fric = 0.24;
  c.dp_nratio = gn / (2.0 * std::sqrt(mc * kn));
  c.dp_sratio = gt / (2.0 * std::sqrt(mc * kt));
  c.dp_mode = capillary::dem::dashpot_mode::full;
  c.rr_kr_factor = k_roll / kt;  // k_roll R_eff^2 = factor * kt * R_eff^2
  capillary::dem::liquid_params l;
  l.w = w;
  capillary::dem::run_params r;
  r.dt = 1e-5;
  r.gz = -9.81;
  r.skin = 0.45e-3;
  auto s = std::make_unique<sys_t>(c, l, r);
  s->add_wall(capillary::dem::wall<double>::floor(0.0));
  s->add_wall(capillary::dem::wall<double>::cylinder(0.0, 0.0, 0.030, -1.0, 1.0));
  for (const bead& b : beads)
    s->add_particle(sys_t::vec(b.x, b.y, b.z), 0.5 * b.d, b.rho, sys_t::vec(b.v[0], b.v[1], b.v[2]),
                    sys_t::vec(b.om[0], b.om[1], b.om[2]));
  s->balance_threads(balance);
  s->prepare();
  return s;
}

void set_threads(int threads) {
#if defined(_OPENMP)
  if (threads > 0) omp_set_num_threads(threads);
#else
  (void)threads;
#endif
}

/// The state of one system after a timed run, as JSON fields.
void describe(cli::json& out, const sys_t& s) {
  const double n = double(s.size());
  out["particles"] = s.size();
  out["pairs_per_particle"] = double(s.pairs()) / n;
  out["contacts_per_particle"] = double(s.contacts()) / n;
  out["wall_contacts"] = s.wall_contacts();
  out["bridges"] = s.bridges();
  out["wall_bridges"] = s.wall_bridges();
  out["in_bridges_m3"] = s.liquid_in_bridges();  // the key of repose's liquid object
  out["kinetic_energy_J"] = s.kinetic_energy();
  out["rotational_energy_J"] = s.rotational_energy();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

/// One timed configuration: a system (shared by the thread counts of one w and balance), a
/// thread count, and what was timed.
struct config {
  sys_t* sys = nullptr;
  double w = 0;
  int balance = 0;
  int threads = 1;
  double seconds = 0;
  double cpu_seconds = 0;           // this process's user + sys during the configuration's blocks
  double busy = 0, jiffies = 0;     // whole-machine busy and total jiffies during them
  std::uint64_t rebuilds = 0;       // neighbour-list rebuilds during them
  std::vector<double> rates;  // particle-steps/s per segment
  std::vector<int> cpus;      // the CPU a one-thread segment was pinned to (-1: not pinned)
};

/// Pins the calling thread to `cpu` (-1: back to `all`).
void pin_to(int cpu, const cpu_set_t& all) {
  if (cpu < 0) {
    sched_setaffinity(0, sizeof all, &all);
    return;
  }
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  if (sched_setaffinity(0, sizeof one, &one) != 0) cli::fail("cannot pin to CPU " + std::to_string(cpu));
}

/// Times every configuration (one, or the combinations of the lists) and prints one JSON object
/// of one shape: {steps, warmup, segments, particles, loadavg_1min, cpus, configs: [...]}, every
/// entry of `configs` with the same keys (`median_rate_by_cpu` null where no block was pinned).
int run_timed(const options& o, const std::vector<bead>& beads) {
  std::vector<std::unique_ptr<sys_t>> systems;
  std::vector<config> configs;
  const int default_threads = capillary::dem::max_threads();  // what --threads 0 means
  for (double w : o.w)
    for (int bal : o.balance) {
      systems.push_back(make_system(beads, w, bal != 0));
      for (int t : o.threads) {
        config c;
        c.sys = systems.back().get();
        c.w = w;
        c.balance = bal;
        c.threads = t > 0 ? t : default_threads;
        configs.push_back(c);
      }
    }
  // the CPUs this process may use, in order; the OpenMP workers already exist (make_system
  // ran a force pass with the default team) and keep the full mask.
  cpu_set_t all;
  CPU_ZERO(&all);
  sched_getaffinity(0, sizeof all, &all);
  std::vector<int> cpu_list;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &all)) cpu_list.push_back(c);
  const bool several = configs.size() > 1;
  const long segments = o.segments > 0 ? o.segments : (several ? 10 : 1);
  if (o.steps < segments) cli::fail("--steps must be at least --segments");
  // one-thread blocks are pinned when blocks take turns (several configurations or segments)
  const bool pin = several || segments > 1;
  for (auto& s : systems) s->run(std::uint64_t(o.warmup));
  const double n = double(beads.size());
  const std::vector<long> cuts = [&] {
    std::vector<long> c(std::size_t(segments) + 1);
    for (long k = 0; k <= segments; ++k) c[std::size_t(k)] = o.steps * k / segments;
    return c;
  }();
  for (long k = 0; k < segments; ++k) {
    const long len = cuts[std::size_t(k) + 1] - cuts[std::size_t(k)];
    for (std::size_t q = 0; q < configs.size(); ++q) {
      config& c = configs[k % 2 ? configs.size() - 1 - q : q];
      const int cpu = pin && c.threads == 1 ? cpu_list[std::size_t(k) % cpu_list.size()] : -1;
      pin_to(cpu, all);
      c.cpus.push_back(cpu);
      set_threads(c.threads);
      const std::uint64_t rebuilds0 = c.sys->rebuilds();
      const auto [b0, j0] = cpu_sample();
      const double cpu0 = process_cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      c.sys->run(std::uint64_t(len));
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      c.cpu_seconds += process_cpu_seconds() - cpu0;
      const auto [b1, j1] = cpu_sample();
      c.busy += b1 - b0;
      c.jiffies += j1 - j0;
      c.rebuilds += c.sys->rebuilds() - rebuilds0;
      c.seconds += dt;
      c.rates.push_back(n * double(len) / dt);
    }
    pin_to(-1, all);
    if (segments > 1) std::fprintf(stderr, "bench-dem: segment %ld/%ld done\n", k + 1, segments);
  }
  const int ncpu = int(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  double load1 = 0;
  { std::ifstream la("/proc/loadavg"); la >> load1; }
  cli::json out;
  out["steps"] = o.steps;
  out["warmup"] = o.warmup;
  out["segments"] = segments;
  out["particles"] = beads.size();
  out["loadavg_1min"] = load1;
  out["cpus"] = ncpu;
  cli::json list = cli::json::array();
  for (const config& c : configs) {
    cli::json e;
    e["w"] = c.w;
    e["threads"] = c.threads;
    e["balance"] = c.balance != 0;
    e["particle_steps_per_s"] = n * double(o.steps) / c.seconds;
    e["ns_per_particle_step"] = 1e9 * c.seconds / (n * double(o.steps));
    e["loop_s"] = c.seconds;
    e["process_cpu_s"] = c.cpu_seconds;
    e["busy_cores"] = c.jiffies > 0 ? c.busy / c.jiffies * ncpu : 0.0;
    e["rebuilds"] = c.rebuilds;
    e["segment_rates"] = c.rates;
    e["segment_cpus"] = c.cpus;
    e["median_rate_by_cpu"] = nullptr;
    if (c.threads == 1 && pin) {
      cli::json by_cpu = cli::json::object();
      for (int cpu : cpu_list) {
        std::vector<double> v;
        for (std::size_t k = 0; k < c.rates.size(); ++k)
          if (c.cpus[k] == cpu) v.push_back(c.rates[k]);
        if (!v.empty()) by_cpu[std::to_string(cpu)] = median(v);
      }
      e["median_rate_by_cpu"] = by_cpu;
    }
    describe(e, *c.sys);
    e["thread_split"] = c.sys->thread_split();
    std::vector<double> ratio;
    for (std::size_t k = 0; k < c.rates.size(); ++k) ratio.push_back(c.rates[k] / configs.front().rates[k]);
    e["ratio_to_first"] = configs.front().seconds / c.seconds;
    e["median_segment_ratio_to_first"] = median(ratio);
    e["min_segment_ratio_to_first"] = *std::min_element(ratio.begin(), ratio.end());
    e["max_segment_ratio_to_first"] = *std::max_element(ratio.begin(), ratio.end());
    list.push_back(e);
  }
  out["configs"] = list;
  cli::print_json(out);
  return 0;
}

cli::run_callback setup(CLI::App& sub) {
  auto o = std::make_shared<options>();
  sub.add_option("--bed", o->bed,
                 "LAMMPS data file of the settled bed (.gz read through gzip); make it with "
                 "bench/lammps/make_bed.sh FILE")
      ->required();
  sub.add_option("--steps", o->steps, "timed steps (per configuration)")->capture_default_str();
  sub.add_option("--warmup", o->warmup, "untimed steps before the timed ones")->capture_default_str();
  sub.add_option("--threads", o->threads, "OpenMP threads (0: the OpenMP default); a list (1,2) times each in turn")
      ->delimiter(',')
      ->capture_default_str();
  // --w takes units like every water content of the CLI (1% or 0.01); a list times each in turn
  const auto w_text = std::make_shared<std::vector<std::string>>();
  CLI::Option* w_opt =
      sub.add_option("--w", *w_text,
                     "water content m_w/m_s, [0, 1] (0: dry; 1% or 0.01); a list (0,1%) times each in turn [" +
                         cli::units_help(cli::quantity_kind::fraction) + "]")
          ->delimiter(',')
          ->default_str("0");
  sub.add_option("--segments", o->segments,
                 "timed blocks per configuration, run in turn (default: 1, or 10 with several configurations)");
  sub.add_option("--balance", o->balance,
                 "size the threads' particle ranges by their measured speed (0: equal); a list (0,1) times each in turn")
      ->delimiter(',')
      ->capture_default_str();
  sub.footer("Prints {steps, warmup, segments, particles, loadavg_1min, cpus, configs: [...]}: one entry per\n"
             "configuration (w, threads, balance, particle_steps_per_s, segment_rates, ratios, ...), the\n"
             "same keys for one configuration as for several.\n"
             "Make the bed with bench/lammps/make_bed.sh FILE (LAMMPS); workload and model mapping:\n"
             "bench/lammps/README.md, docs/dem.md.");
  return [o, w_text, w_opt]() -> int {
    if (w_opt->count()) {
      o->w.clear();
      for (const std::string& t : *w_text) o->w.push_back(cli::parse_quantity(t, cli::quantity_kind::fraction, "w"));
    }
    capillary::check::in_range("steps", double(o->steps), 1, 1e12, true);
    capillary::check::in_range("warmup", double(o->warmup), 0, 1e12, true);
    capillary::check::in_range("segments", double(o->segments), 0, 1e6, true);
    if (o->threads.empty() || o->w.empty()) cli::fail("--threads and --w need at least one value");
    for (int t : o->threads) capillary::check::in_range("threads", double(t), 0, 1024, true);
    for (double w : o->w) capillary::check::in_range("w", w, 0, 1, true);
#if !defined(_OPENMP)
    for (int t : o->threads)
      if (t > 1) cli::warn("built without OpenMP: running on one thread");
#endif
    const std::vector<bead> beads = read_bed(o->bed);
    if (o->balance.empty()) cli::fail("--balance needs a value");
    return run_timed(*o, beads);
  };
}

const cli::register_command reg{"bench-dem", "Time capillary::dem on the LAMMPS packed-bed workload", setup};

}  // namespace cli_bench_dem

// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary study PLAN`: runs a matrix of `capillary repose` cards (study_plan.hpp) as
///        child processes, --jobs at a time, resumable, sharing settled packings, into one CSV.
///
/// Directory (`--out DIR`):
///   packings/KEY/   one settled packing per group of runs that differ only after the settle
///                   (`capillary repose --packing-only --save-packing`): packing.bin, log.txt
///                   (checkpoint.bin while the settle is unfinished: resumed like a run)
///   runs/ID/        one `capillary repose --out` directory per run (result.json when done,
///                   checkpoint.bin while unfinished), plus stdout.json and log.txt
///   results.csv     one row per finished run, in plan order (rewritten after every run; several
///                   plans may share DIR one after another, results.csv is then the last one's:
///                   give each its --csv). Several study processes may share DIR (other plans
///                   that share packings, or the same plan): each job holds its directory's
///                   `lock` (flock) while it runs, so a job that another process runs is waited
///                   for and then skipped if finished, never run twice at once.
/// A run whose result.json exists is done and skipped; one with a checkpoint is resumed
/// (`--resume`); the others start from their group's packing (`--from-packing`), which gives
/// the same bits as the run from scratch that the CSV's `command` column spells out. SIGINT or
/// SIGTERM is passed on to the running children, which checkpoint; run the study again to go on.
#include "command.hpp"
#include "study_plan.hpp"

#include <capillary/bond.hpp>
#include <capillary/constants.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <spawn.h>
#include <sstream>
#include <sys/file.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace cli_study {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

namespace cli = capillary_cli;
namespace st = capillary_cli::study;
namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop(int s) { g_stop = s; }

struct study_options {
  std::string plan, out = "study", csv;
  int jobs = 1;
  bool dry_run = false;
  double progress = 60;
  /// No run or packing starts later than this after the study's start [s] (a batch job's time
  /// limit less a run's length); the running ones finish, the rest waits for the next invocation.
  double start_deadline = std::numeric_limits<double>::infinity();
};

/// One child process to run: a packing or a run.
struct job {
  bool packing = false;
  std::string name;                ///< packing key or run id
  fs::path dir;
  std::vector<std::string> args;   ///< after the program name, from the start
  std::vector<std::string> resume_args;  ///< the same, from dir's checkpoint
  pid_t pid = -1;
  int lock = -1;                   ///< dir/lock, held while the job runs (take_lock())
  bool waiting_reported = false;   ///< "running in another study" said once
  clock_type::time_point started;
};

/// The arguments a job starts with now: from its checkpoint if it has one (an interrupted run,
/// or one another study began), else from the start.
const std::vector<std::string>& current_args(const job& j) {
  return fs::exists(j.dir / "checkpoint.bin") ? j.resume_args : j.args;
}

/// Takes the job directory's lock (flock on dir/lock): -1 if another process holds it (another
/// `capillary study` on the same --out runs this job), else the descriptor to close when the job
/// ends. The kernel releases it when its holder dies, however it dies.
int take_lock(const fs::path& dir) {
  const int fd = ::open((dir / "lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("capillary study: cannot open " + (dir / "lock").string() + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

std::optional<cli::json> read_json(const fs::path& p) {
  std::ifstream is(p);
  if (!is) return std::nullopt;
  try {
    return cli::json::parse(is);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// A finished run: its result.json exists and holds an angle.
std::optional<cli::json> finished(const fs::path& run_dir) {
  auto j = read_json(run_dir / "result.json");
  if (j && j->contains("alpha_deg")) return j;
  return std::nullopt;
}

/// The options of a resumed run that the checkpoint does not hold (they do not change the result).
void add_run_time_options(std::vector<std::string>& args, const st::options& opts) {
  for (const auto& k : {"threads", "progress", "checkpoint-every"})
    if (opts.count(k)) args.insert(args.end(), {std::string("--") + k, opts.at(k)});
}

pid_t spawn(const std::string& exe, const job& j) {
  std::vector<std::string> argv_s{exe};
  const std::vector<std::string>& args = current_args(j);
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string out = (j.dir / "stdout.json").string(), err = (j.dir / "log.txt").string();
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("capillary study: cannot start " + exe + ": " + std::strerror(rc));
  return pid;
}

std::string shell_quote(const std::string& s) {
  if (s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789%+-./:=_,") ==
      std::string::npos)
    return s;
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string last_line(const fs::path& p) {
  std::ifstream is(p);
  std::string line, last;
  while (std::getline(is, line))
    if (!line.empty()) last = line;
  return last;
}

/// The CSV row of a finished run (columns of csv_header()).
std::vector<std::string> csv_row(const st::run& r, const fs::path& run_dir, const cli::json& j) {
  const cli::json& card = j.at("card");
  const cli::json& geo = card.at("geometry");
  const cli::json& liq = card.at("liquid");
  const double gamma = liq.at("gamma_N_per_m"), theta = liq.at("theta_rad"), rho_w = liq.at("rho_w_kg_per_m3");
  const double r_min = geo.at("r_min_m"), rho_s = geo.at("rho_s_kg_per_m3"), w = card.at("w");
  const double g = -double(card.at("run").at("g_m_per_s2").at(2));
  // Eqs. 8-12 in both conventions, as `capillary predict` computes them (0 for a dry run).
  std::string bo_p = "0", bo_c = "0";
  if (w > 0) {
    using policy = capillary::raw<double>;
    const capillary::bond_inputs<policy> in{gamma, theta, r_min, rho_s, rho_w, g, w};
    bo_p = fmt::format("{:.17g}", capillary::bond_number<policy>(in, capillary::bond_convention::printed).bond);
    bo_c = fmt::format("{:.17g}", capillary::bond_number<policy>(in, capillary::bond_convention::consistent).bond);
  }
  const auto num = [](const cli::json& v) { return v.is_null() ? std::string() : fmt::format("{:.17g}", double(v)); };
  const cli::json& params = card.at("law").at("parameters");
  const std::string wall = params.contains("wall") ? params.at("wall").get<std::string>() : std::string();
  const double deposit = j.at("deposit");
  const double bridges = j.at("liquid").at("bridges");
  std::string cmd = "capillary repose";
  for (const std::string& a : st::repose_args(r.opts)) cmd += " " + shell_quote(a);
  cmd += " --out " + shell_quote(run_dir.string());
  const cli::json& pk = j.contains("packing") ? j.at("packing") : cli::json::object();
  // the plan's preset, not result.json's (a resumed run's JSON names its preset "resumed")
  const std::string preset = r.opts.count("preset") ? r.opts.at("preset") : std::string("small");
  return {preset,
          num(geo.at("diameter_m")),
          std::to_string(card.at("seed").get<std::uint64_t>()),
          num(card.at("w")),
          num(liq.at("gamma_N_per_m")),
          fmt::format("{:.17g}", theta / capillary::constants<double>::deg),
          num(geo.at("r_min_m")),
          num(geo.at("rho_s_kg_per_m3")),
          fmt::format("{:.17g}", g),
          wall,
          bo_p,
          bo_c,
          num(j.at("alpha_deg")),
          num(j.at("alpha_std_deg")),
          num(j.at("alpha_silhouette_deg")),
          num(j.at("alpha_height_deg")),
          std::to_string(j.at("particles").get<std::uint64_t>()),
          std::to_string(j.at("stuck_to_wall").get<std::uint64_t>()),
          deposit > 0 ? fmt::format("{:.6g}", 2 * bridges / deposit) : std::string("0"),
          pk.contains("porosity_core") ? num(pk.at("porosity_core")) : std::string(),
          pk.contains("fill_height_m") ? num(pk.at("fill_height_m")) : std::string(),
          num(j.at("wall_s")),
          j.contains("commit") ? j.at("commit").get<std::string>() : std::string("unknown"),
          cmd,
          pk.contains("porosity_bulk") ? num(pk.at("porosity_bulk")) : std::string(),
          std::to_string(j.at("deposit").get<std::uint64_t>()),
          std::to_string(j.at("runaway").get<std::uint64_t>()),
          num(j.at("window").at("H_heap_m")),
          num(j.at("liquid").at("bridges")),
          num(j.at("liquid").at("wall_bridges")),
          r.id};
}

const char* csv_header() {
  return "preset,diameter_m,seed,w,gamma_N_per_m,theta_deg,r_min_m,rho_s_kg_per_m3,g_m_per_s2,wall_reading,"
         "Bo_printed,Bo_consistent,alpha_deg,alpha_std_deg,alpha_silhouette_deg,alpha_height_deg,particles,"
         "stuck_to_wall,bridges_per_bead,porosity,fill_height_m,wall_s,commit,command,porosity_bulk,deposit,"
         "runaway,H_heap_m,bridges,wall_bridges,run_id";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// Rewrites the CSV (temp + rename) from every finished run. Returns the number of rows.
std::size_t write_csv(const std::vector<st::run>& runs, const fs::path& out, const std::string& extra) {
  std::ostringstream os;
  os << csv_header() << '\n';
  std::size_t rows = 0;
  for (const st::run& r : runs) {
    const fs::path d = out / "runs" / r.id;
    const auto j = finished(d);
    if (!j) continue;
    try {
      const auto row = csv_row(r, d, *j);
      for (std::size_t k = 0; k < row.size(); ++k) os << (k ? "," : "") << csv_field(row[k]);
      os << '\n';
      ++rows;
    } catch (const std::exception& e) {
      cli::warn("run " + r.id + ": result.json not understood (" + e.what() + "); left out of the CSV");
    }
  }
  for (const fs::path& p : {out / "results.csv", extra.empty() ? fs::path() : fs::path(extra)}) {
    if (p.empty()) continue;
    // a name of this process's own: several study processes may share one --out
    const fs::path tmp = p.string() + ".tmp." + std::to_string(::getpid());
    {
      std::ofstream f(tmp);
      f << os.str();
      if (!f) throw cli::bad_input("cannot write " + tmp.string());
    }
    fs::rename(tmp, p);
  }
  return rows;
}

int run_study(const study_options& o) {
  std::ifstream pf(o.plan);
  if (!pf) cli::fail("cannot open PLAN '" + o.plan + "'");
  cli::json plan;
  try {
    plan = cli::json::parse(pf);
  } catch (const std::exception& e) {
    cli::fail("PLAN '" + o.plan + "' is not valid JSON: " + e.what());
  }
  const std::vector<st::run> runs = st::expand(plan);
  if (o.jobs < 1) throw capillary::invalid_argument("jobs", o.jobs, "[1, inf)");
  if (!(o.start_deadline >= 0)) throw capillary::invalid_argument("start-deadline", o.start_deadline, "[0, inf) s");
  const fs::path out(o.out);
  const std::string exe = fs::read_symlink("/proc/self/exe").string();

  // What is left to do.
  std::deque<job> packings, pending;
  std::set<std::string> packing_keys;
  std::size_t done = 0;
  for (const st::run& r : runs) {
    const fs::path d = out / "runs" / r.id;
    if (finished(d)) {
      ++done;
      continue;
    }
    job j;
    j.name = r.id;
    j.dir = d;
    const fs::path pk = out / "packings" / r.packing / "packing.bin";
    j.resume_args = {"repose", "--resume", d.string(), "--no-render"};
    add_run_time_options(j.resume_args, r.opts);
    j.args = {"repose"};
    for (const std::string& a : st::repose_args(r.opts)) j.args.push_back(a);
    j.args.insert(j.args.end(), {"--out", d.string(), "--from-packing", pk.string()});
    if (!fs::exists(d / "checkpoint.bin") && !fs::exists(pk) && packing_keys.insert(r.packing).second) {
      job p;
      p.packing = true;
      p.name = r.packing;
      p.dir = out / "packings" / r.packing;
      // an interrupted settle goes on from its checkpoint
      p.resume_args = {"repose", "--resume", p.dir.string()};
      add_run_time_options(p.resume_args, r.opts);
      p.args = {"repose"};
      for (const std::string& a : st::repose_args(r.opts, st::post_settle_options())) p.args.push_back(a);
      p.args.insert(p.args.end(), {"--w", "0", "--out", p.dir.string()});
      for (auto* a : {&p.args, &p.resume_args})
        a->insert(a->end(), {"--packing-only", "--no-render", "--save-packing", pk.string()});
      packings.push_back(std::move(p));
    }
    pending.push_back(std::move(j));
  }
  std::cerr << fmt::format("capillary study: {} runs, {} done, {} to run, {} packings to settle, {} jobs at a time\n",
                           runs.size(), done, pending.size(), packings.size(), o.jobs);
  if (o.dry_run) {
    cli::json j = cli::json::array();
    for (const auto* q : {&packings, &pending})
      for (const job& x : *q) {
        std::string cmd = "capillary";
        for (const std::string& a : current_args(x)) cmd += " " + shell_quote(a);
        j.push_back({{"kind", x.packing ? "packing" : "run"}, {"name", x.name}, {"command", cmd}});
      }
    cli::print_json(cli::json{{"runs", runs.size()}, {"done", done}, {"jobs", j}});
    return 0;
  }
  fs::create_directories(out / "runs");
  fs::create_directories(out / "packings");
  write_csv(runs, out, o.csv);

  g_stop = 0;
  auto old_int = std::signal(SIGINT, on_stop);
  auto old_term = std::signal(SIGTERM, on_stop);
  std::vector<job> running;
  std::size_t failed = 0, finished_now = 0;
  double run_seconds = 0;  // wall seconds of the runs finished in this invocation
  const std::size_t total_work = pending.size();
  const auto t0 = clock_type::now();
  auto last_report = t0;
  const auto seconds_since = [](clock_type::time_point t) {
    return std::chrono::duration<double>(clock_type::now() - t).count();
  };
  const auto packing_ready = [&](const job& j) {
    if (fs::exists(j.dir / "checkpoint.bin")) return true;  // a resume
    for (std::size_t k = 0; k + 1 < j.args.size(); ++k)
      if (j.args[k] == "--from-packing") return fs::exists(j.args[k + 1]);
    return true;
  };
  // a job whose lock another study holds waits (it is tried again); one that the other study
  // has finished meanwhile is dropped (a run's row comes from its result.json)
  std::size_t busy = 0;  // jobs of this pass held by another study
  const auto done_elsewhere = [&](const job& j) {
    return j.packing ? fs::exists(j.dir / "packing.bin") : finished(j.dir).has_value();
  };
  // starts j if its lock is free: true if started (or no longer needed), false if busy
  const auto try_start = [&](job& j) {
    fs::create_directories(j.dir);
    const int fd = take_lock(j.dir);
    if (fd < 0) {
      if (!j.waiting_reported)
        std::cerr << fmt::format("capillary study: {} {} is running in another study on {} (its lock is held); "
                                 "waiting\n", j.packing ? "packing" : "run", j.name, out.string());
      j.waiting_reported = true;
      ++busy;
      return false;
    }
    if (done_elsewhere(j)) {
      ::close(fd);
      std::cerr << fmt::format("capillary study: {} {} was finished by another study\n", j.packing ? "packing" : "run",
                               j.name);
      return true;
    }
    j.lock = fd;
    j.started = clock_type::now();
    j.pid = spawn(exe, j);
    std::cerr << fmt::format("capillary study: start {} {}\n", j.packing ? "packing" : "run", j.name);
    running.push_back(std::move(j));
    return true;
  };
  bool deadline_passed = false;  // --start-deadline: nothing more starts
  while (!g_stop && (!running.empty() || (!deadline_passed && (!packings.empty() || !pending.empty())))) {
    if (!deadline_passed && seconds_since(t0) > o.start_deadline) {
      deadline_passed = true;
      if (!packings.empty() || !pending.empty())
        std::cerr << fmt::format("capillary study: start deadline ({:g} s) passed: {} runs and {} packings not "
                                 "started; the running ones finish; run the same command to go on\n",
                                 o.start_deadline, pending.size(), packings.size());
    }
    // start what can start: runs whose packing exists first (results early), then packings
    busy = 0;
    for (auto* q : {&pending, &packings})
      for (auto it = q->begin(); it != q->end() && int(running.size()) < o.jobs && !g_stop && !deadline_passed;) {
        if ((q == &pending && !packing_ready(*it)) || !try_start(*it)) {
          ++it;
          continue;
        }
        it = q->erase(it);
      }
    if (running.empty() && deadline_passed) break;
    if (running.empty() && busy > 0) {  // only jobs of another study are left: wait for it
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      continue;
    }
    if (running.empty()) {  // nothing runs and nothing can start: their packings failed
      for (const job& j : pending) {
        std::cerr << "capillary study: run " << j.name << " not started: its packing failed\n";
        ++failed;
      }
      pending.clear();
      break;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (seconds_since(last_report) >= o.progress) {
        last_report = clock_type::now();
        const double mean = finished_now ? run_seconds / double(finished_now) : 0;
        const std::size_t left = pending.size() + running.size();
        std::cerr << fmt::format("capillary study: {:.0f} s, {}/{} runs finished in this session, {} failed{}\n",
                                 seconds_since(t0), finished_now, total_work, failed,
                                 mean > 0 ? fmt::format(", ETA {:.0f} min", mean * double(left) / o.jobs / 60) : "");
        for (const job& j : running)
          std::cerr << "  " << j.name << ": " << last_line(j.dir / "log.txt") << '\n';
      }
      continue;
    }
    auto it = std::find_if(running.begin(), running.end(), [pid](const job& j) { return j.pid == pid; });
    if (it == running.end()) continue;
    job j = std::move(*it);
    running.erase(it);
    ::close(j.lock);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const double secs = seconds_since(j.started);
    if (j.packing) {
      if (!ok && g_stop) continue;  // interrupted: it checkpointed, the next invocation resumes it
      if (!ok) {
        ++failed;
        std::cerr << fmt::format("capillary study: packing {} FAILED (status {}): {}\n", j.name, status,
                                 last_line(j.dir / "log.txt"));
        // its runs cannot start: drop them
        const std::string p = (j.dir / "packing.bin").string();
        for (auto q = pending.begin(); q != pending.end();) {
          if (std::find(q->args.begin(), q->args.end(), p) != q->args.end()) {
            std::cerr << "capillary study: run " << q->name << " not started: its packing failed\n";
            ++failed;
            q = pending.erase(q);
          } else {
            ++q;
          }
        }
      } else {
        std::cerr << fmt::format("capillary study: packing {} settled in {:.0f} s\n", j.name, secs);
      }
      continue;
    }
    if (!ok) {
      if (g_stop) continue;  // interrupted: it checkpointed
      ++failed;
      std::cerr << fmt::format("capillary study: run {} FAILED (status {}): {}\n", j.name, status,
                               last_line(j.dir / "log.txt"));
      continue;
    }
    ++finished_now;
    run_seconds += secs;
    const auto res = finished(j.dir);
    write_csv(runs, out, o.csv);
    const std::size_t left = pending.size() + running.size();
    const double mean = run_seconds / double(finished_now);
    std::cerr << fmt::format("capillary study: [{}/{}] {} alpha = {:.2f} deg in {:.0f} s; ETA {:.0f} min\n",
                             finished_now, total_work, j.name, res ? double(res->at("alpha_deg")) : 0.0, secs,
                             mean * double(left) / o.jobs / 60);
  }
  if (g_stop) {
    for (const job& j : running) kill(j.pid, SIGINT);
    for (const job& j : running) {
      int s = 0;
      waitpid(j.pid, &s, 0);
      ::close(j.lock);
    }
    std::cerr << "capillary study: interrupted; the running runs wrote their checkpoints; run the same command to "
                 "go on\n";
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  const std::size_t rows = write_csv(runs, out, o.csv);
  cli::json j{{"runs", runs.size()},
              {"finished", rows},
              {"finished_now", finished_now},
              {"failed", failed},
              {"not_started", deadline_passed ? pending.size() : std::size_t(0)},
              {"csv", (out / "results.csv").string()},
              {"csv_copy", o.csv},
              {"status", g_stop ? "interrupted" : failed ? "failed" : rows == runs.size() ? "complete" : "incomplete"},
              {"wall_s", seconds_since(t0)}};
  cli::print_json(j);
  if (g_stop) return 128 + int(g_stop);
  return failed ? 1 : 0;
}

cli::run_callback setup(CLI::App& sub) {
  auto o = std::make_shared<study_options>();
  sub.footer(
      "PLAN (JSON): {\"base\": {OPTION: VALUE}, \"matrix\": [{OPTION: [VALUES]}], \"rows\": [{OPTION: VALUE}]},\n"
      "OPTION a capillary repose option without '--' (w, seed, preset, gamma, theta, r-min, threads, ...).\n"
      "Example: {\"base\": {\"preset\": \"paper\", \"threads\": 1}, \"matrix\": [{\"w\": [0, \"1%\"], \"seed\": [1, 2]}]}\n"
      "Runs that differ only in what acts after the settle share one settled packing; finished runs are\n"
      "skipped and interrupted ones resumed when the same command runs again.");
  sub.add_option("PLAN", o->plan, "The study plan (JSON)")->required();
  sub.add_option("--out", o->out, "Study directory (packings/, runs/, results.csv)")->default_str("study");
  sub.add_option("--jobs", o->jobs, "Runs at a time (each with the plan's --threads)")->default_str("1");
  sub.add_option("--csv", o->csv,
                 "Also write the CSV to this file (several plans may share one --out, whose results.csv is then the "
                 "plan run last)");
  sub.add_flag("--dry-run", o->dry_run, "Print the commands that would run, run nothing");
  cli::add_quantity(sub, "--progress", o->progress, cli::quantity_kind::time,
                    "Status of the running runs on stderr every this much wall-clock time", "60s");
  cli::add_quantity(sub, "--start-deadline", o->start_deadline, cli::quantity_kind::time,
                    "Start no run or packing later than this after the study's start (a batch job's time limit "
                    "less a run's length); the running ones finish, the rest waits for the same command again",
                    "none");
  return [o]() -> int { return run_study(*o); };
}

const cli::register_command reg{"study", "Runs a plan of capillary repose cards (resumable), one CSV", setup};

}  // namespace cli_study

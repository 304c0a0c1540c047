#include "app/sweep.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "app/case_worker.h"
#include "app/child_process.h"
#include "app/cli.h"
#include "app/exit_codes.h"
#include "app/interrupt.h"
#include "app/plot.h"
#include "app/settle_groups.h"
#include "app/sweep_mpi.h"
#include "app/sweep_plan.h"
#include "io/input_file.h"
#include "io/output_error.h"
#include "io/output_file.h"
#include "scenes/input_error.h"
#include "scenes/scene_file.h"

namespace occsim::app {
namespace {

namespace fs = std::filesystem;

// Returns the contents of a file the sweep or its cases wrote (empty if there is none).
std::string read_file(const fs::path& p) { return io::read_own_file(p.string()).value_or(""); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Returns sweep.csv for the plan from what the case folders hold.
std::string sweep_table(const SweepPlan& plan, const fs::path& dir) {
  const std::vector<SweepCase> cases = plan.cases();
  std::vector<std::string> keys;  // summary scalars, in the order of the first summary found
  std::vector<nlohmann::ordered_json> summaries(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path s = dir / "cases" / cases[i].id / "summary.json";
    if (!fs::exists(s)) continue;
    summaries[i] = nlohmann::ordered_json::parse(read_file(s));
    if (keys.empty())
      for (const auto& [k, v] : summaries[i].items())
        // Wall time differs from run to run; the table must not.
        if ((v.is_number() || v.is_null()) && k != "wall_time_s" && k != "failure")
          keys.push_back(k);
  }
  std::string out = "case_id";
  for (const SweepParam& p : plan.params) out += "," + csv_field(p.key);
  out += ",status";
  for (const std::string& k : keys) out += "," + k;
  out += "\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    out += csv_field(cases[i].id);
    for (const std::string& v : cases[i].values) out += "," + csv_field(v);
    const nlohmann::ordered_json& s = summaries[i];
    std::string status;
    if (s.is_object())
      status =
          s["complete"].get<bool>() ? "ok" : "failed: unstable: " + s["failure"].get<std::string>();
    else if (fs::exists(dir / "cases" / (cases[i].id + ".failed")))
      status = "failed: " + read_file(dir / "cases" / (cases[i].id + ".failed"));
    else
      status = "failed: not run";
    out += "," + csv_field(status);
    for (const std::string& k : keys)
      out +=
          "," + (s.is_object() && s.contains(k) && s[k].is_number() ? s[k].dump() : std::string());
    out += "\n";
  }
  return out;
}

struct Shard {
  int index = 1, count = 1;
};

Shard parse_shard(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || s.count < 1 || s.index < 1 ||
      s.index > s.count || in.peek() != std::char_traits<char>::eof())
    throw scenes::InputError({{"command line", 0, "--shard",
                               "\"" + text + "\" is not a share (allowed: I/N with 1 <= I <= N)"}});
  return s;
}

// Returns if the scene takes at least one of the parameter's values (trying them in order);
// throws the first value's scenes::InputError, naming --param, if it takes none.
void check_some_value_accepted(const std::string& scene_path, const SweepParam& p) {
  std::optional<scenes::InputError> first;
  for (const std::string& v : p.values) {
    try {
      scenes::read_scene_file(scene_path, {p.key + "=" + v});
      return;
    } catch (const scenes::InputError& e) {
      if (!first) first = e;
    }
  }
  std::vector<scenes::Diagnostic> diagnostics = first->diagnostics();
  for (scenes::Diagnostic& d : diagnostics)
    if (d.key == "--set " + p.key) {
      d.key = "--param " + p.key;
      d.problem += "; no value of the sweep is accepted";
    }
  throw scenes::InputError(diagnostics);
}

// A case running in a child process: occsim run with the case's --set values.
struct Child {
  pid_t pid;
  std::size_t index;
};

// Returns the occsim run command line of a case (after the program's name); `threads`: the
// case's share of the cores.
std::vector<std::string> case_arguments(const SweepPlan& plan, const SweepCase& c,
                                        const fs::path& dir, bool render, unsigned threads) {
  std::vector<std::string> args = {
      "run",       plan.scene_path,        "--out", (dir / "cases" / c.id).string(), "--no-plot",
      "--threads", std::to_string(threads)};
  if (!render) args.push_back("--no-render");
  for (const std::string& s : c.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

// Returns the path of a case's log (its stderr).
std::string case_log(const SweepCase& c, const fs::path& dir) {
  return (dir / "cases" / (c.id + ".log")).string();
}

// Starts a case as the occsim program (MPI ranks: an MPI process must not fork), on its core.
pid_t spawn_case(const SweepPlan& plan, const SweepCase& c, const fs::path& dir, bool render) {
  std::vector<std::string> args = case_arguments(plan, c, dir, render, 1);
  args.insert(args.begin(), "/proc/self/exe");
  const std::string log = case_log(c, dir);
  const pid_t pid = start_program(args, "/dev/null", log);
  // The program is this one (/proc/self/exe): what fails is opening the case's log, or the
  // system's room for another process.
  if (pid < 0) throw io::OutputError(log, "start the case with this log", io::last_os_error());
  return pid;
}

// Runs a case's occsim run command line (without the program's name) as the program would.
int run_case_arguments(const std::vector<std::string>& args) {
  std::vector<const char*> argv = {"occsim"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  return run_program_main(static_cast<int>(argv.size()), argv.data());
}

// A job of the sweep: the copy of this process that runs its cases, and the case it runs.
struct Job {
  std::unique_ptr<CaseWorker> worker;
  std::optional<std::size_t> index;
};

// Gives a case to the job, starting its copy if it has none (or it is gone).
void start_case(Job& job, const SweepPlan& plan, const SweepCase& c, std::size_t index,
                const fs::path& dir, bool render, unsigned threads) {
  if (!job.worker || !job.worker->alive())
    job.worker = std::make_unique<CaseWorker>(run_case_arguments);
  const std::string log = case_log(c, dir);
  if (!job.worker->give(case_arguments(plan, c, dir, render, threads), "/dev/null", log))
    throw io::OutputError(log, "start the case with this log", io::last_os_error());
  job.index = index;
}

// How a case ended.
enum class CaseOutcome {
  kComplete,      // ran to its end (exit 0)
  kFailed,        // unstable (its folder is written), bad input for that value, or killed
  kOutputFailed,  // could not write its outputs (exit kExitOutputFailed): nor will the next cases
};

// Records the outcome of a finished child (a failure note for cases that wrote no run folder);
// returns how it ended.
CaseOutcome record(const SweepCase& c, const fs::path& dir, int status) {
  const fs::path failed = dir / "cases" / (c.id + ".failed");
  const fs::path log = dir / "cases" / (c.id + ".log");
  if (WIFEXITED(status) &&
      (WEXITSTATUS(status) == kExitOk || WEXITSTATUS(status) == kExitUnstable)) {
    fs::remove(failed);
    return WEXITSTATUS(status) == kExitOk ? CaseOutcome::kComplete : CaseOutcome::kFailed;
  }
  std::string reason;
  if (WIFSIGNALED(status)) {
    reason = "killed by signal " + std::to_string(WTERMSIG(status));
  } else {
    std::istringstream in(read_file(log));
    std::getline(in, reason);
    if (reason.empty()) reason = "occsim run exited with " + std::to_string(WEXITSTATUS(status));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOutputFailed)
    return CaseOutcome::kOutputFailed;
  io::write_file(failed, reason);
  return CaseOutcome::kFailed;
}

// Returns the first line a case's run wrote to its log.
std::string first_log_line(const SweepCase& c, const fs::path& dir) {
  std::istringstream in(read_file(dir / "cases" / (c.id + ".log")));
  std::string line;
  std::getline(in, line);
  return line;
}

// Stops the running cases (SIGTERM: each removes its unfinished folder) and waits for them.
void end_cases(const std::vector<Child>& running) {
  for (const Child& c : running) ::kill(c.pid, SIGTERM);
  for (const Child& c : running) ::waitpid(c.pid, nullptr, 0);
}

// Stops the jobs' running cases (SIGTERM: each removes its unfinished folder) and their copies,
// and waits for them.
void end_jobs(std::vector<Job>& jobs) {
  for (const Job& j : jobs)
    if (j.index && j.worker->alive()) ::kill(j.worker->pid(), SIGTERM);
  jobs.clear();
}

// Reports the stop of `running` cases and throws Interrupted; the cases complete so far stay,
// and rerunning the sweep finishes it.
[[noreturn]] void report_stop(std::size_t running, std::ostream& err) {
  err << "\noccsim sweep: stopped " << running
      << " running cases; rerun the same command to finish the sweep\n";
  throw Interrupted(interrupt_signal());
}

// Stops the running cases and throws Interrupted.
[[noreturn]] void stop_cases(const std::vector<Child>& running, std::ostream& err) {
  end_cases(running);
  report_stop(running.size(), err);
}

// Reports, in one line, a case that could not write its outputs (the sweep stops: the cases
// after it would fail alike); returns kExitOutputFailed.
int output_failed(const SweepCase& c, const fs::path& dir, std::ostream& err) {
  std::string reason = first_log_line(c, dir);  // "occsim: PATH: cannot ...; unfinished ..."
  if (reason.rfind("occsim: ", 0) == 0) reason.erase(0, 8);
  reason = reason.substr(0, reason.find("; "));
  err << "occsim sweep: case " << c.id << ": " << reason
      << "; sweep stopped, complete cases kept (rerun the same command to finish it)\n";
  return kExitOutputFailed;
}

// Runs one case to completion in a child process and records its outcome; on SIGINT or
// SIGTERM stops it and throws Interrupted.
// Returns how it ended.
CaseOutcome run_case(const SweepPlan& plan, const SweepCase& c, const fs::path& dir, bool render,
                     std::ostream& err) {
  // One case per MPI rank, one rank per core: the case has its core.
  const std::vector<Child> child = {{spawn_case(plan, c, dir, render), 0}};
  int status = 0;
  while (::waitpid(child.front().pid, &status, 0) < 0)
    if (interrupt_requested()) stop_cases(child, err);
  return record(c, dir, status);
}

// Returns whether case i draws frames (--render all, or first for case 0).
bool renders(const SweepOptions& o, std::size_t i) {
  return o.render == "all" || (o.render == "first" && i == 0);
}

std::string duration(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%d:%02d", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return text;
}

}  // namespace

int run_sweep(const SweepOptions& o, std::ostream& out, std::ostream& err) {
  if (!o.merge_dir.empty()) {
    const fs::path dir(o.merge_dir);
    const SweepPlan plan = parse_plan(read_file(dir / "sweep.plan"), (dir / "sweep.plan").string());
    io::write_file(dir / "sweep.csv", sweep_table(plan, dir));
    if (o.plot) make_plots("sweep", dir.string(), err);
    out << (dir / "sweep.csv").string() << ": " << plan.cases().size() << " cases\n";
    return kExitOk;
  }
  if (o.out_dir.empty())
    throw scenes::InputError({{"command line", 0, "--out", "missing (allowed: a sweep folder)"}});
  if (o.render != "none" && o.render != "first" && o.render != "all")
    throw scenes::InputError({{"command line", 0, "--render",
                               "\"" + o.render + "\" is not allowed (allowed: none, first, all)"}});
  const Shard shard = parse_shard(o.shard);
  SweepPlan plan;
  plan.scene_path = fs::absolute(o.scene_path).string();
  for (const std::string& p : o.params) plan.params.push_back(parse_param(p));
  check_case_count(plan);
  // A bad scene, or a parameter none of whose values it takes (an unknown key, a wrong kind),
  // stops the sweep before it starts; a single impossible value fails its cases alone.
  scenes::read_scene_file(plan.scene_path, {});
  for (const SweepParam& p : plan.params) check_some_value_accepted(plan.scene_path, p);
  const fs::path dir(o.out_dir);
  io::create_folders(dir / "cases");
  const fs::path plan_file = dir / "sweep.plan";
  if (fs::exists(plan_file) && read_file(plan_file) != plan_text(plan))
    throw scenes::InputError({{plan_file.string(), 0, "plan",
                               "holds a different sweep (allowed: the same command to resume, or "
                               "a new --out folder)"}});
  if (!fs::exists(plan_file)) io::write_file(plan_file, plan_text(plan));

  const std::vector<SweepCase> cases = plan.cases();
  std::vector<std::size_t> todo;
  std::size_t done = 0, failures = 0, mine = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) != shard.index - 1) continue;
    ++mine;
    if (fs::exists(dir / "cases" / cases[i].id / "summary.json"))
      ++done;  // complete: its folder was renamed into place
    else
      todo.push_back(i);
  }
#ifdef OCCSIM_WITH_MPI
  if (mpi_launched()) {
    // Ranks above 0 run cases; rank 0 hands them out one at a time and writes sweep.csv.
    const int rank = mpi_sweep(todo, [&](std::size_t i) {
      if (run_case(plan, cases[i], dir, renders(o, i), err) == CaseOutcome::kOutputFailed)
        mpi_abort(output_failed(cases[i], dir, err));
    });
    if (rank == 0 && shard.count == 1) io::write_file(dir / "sweep.csv", sweep_table(plan, dir));
    if (rank == 0) out << (dir / "sweep.csv").string() << ": " << mine << " cases (MPI)\n";
    return kExitOk;
  }
#endif
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs = static_cast<std::size_t>(o.jobs > 0 ? o.jobs : static_cast<int>(cores));
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  const std::size_t skipped = done;
  const auto progress = [&] {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t ran = done - skipped;
    const double eta =
        ran > 0 ? elapsed / static_cast<double>(ran) * static_cast<double>(mine - done) : 0;
    err << (terminal ? "\r" : "") << "occsim sweep: " << done << "/" << mine << " cases, "
        << failures << " failed, " << duration(elapsed) << " elapsed, ETA " << duration(eta)
        << (terminal ? "   " : "\n") << std::flush;
  };
  // A case killed with its sweep left CASE.partial-PID; the case's rerun removes it (RunDirectory
  // clears the abandoned folders beside the one it writes), here and under MPI alike.
  std::vector<Job> running_jobs(jobs);
  const auto busy = [&] {
    return static_cast<std::size_t>(std::count_if(running_jobs.begin(), running_jobs.end(),
                                                  [](const Job& j) { return j.index; }));
  };
  std::list<std::size_t> pending(todo.begin(), todo.end());
  SettleGroups groups(plan.scene_path);
  const unsigned threads = std::max(1u, cores / static_cast<unsigned>(jobs));
  while (!pending.empty() || busy() > 0) {
    for (Job& job : running_jobs) {
      if (job.index) continue;
      const auto i = std::find_if(pending.begin(), pending.end(), [&](std::size_t k) {
        return groups.may_start(cases[k], k);
      });
      if (i == pending.end()) break;  // the rest wait for a case that is settling
      start_case(job, plan, cases[*i], *i, dir, renders(o, *i), threads);
      pending.erase(i);
    }
    if (interrupt_requested()) {
      const std::size_t stopped = busy();
      end_jobs(running_jobs);
      report_stop(stopped, err);
    }
    std::vector<pollfd> ended;
    for (const Job& j : running_jobs)
      if (j.index) ended.push_back({j.worker->ended_fd(), POLLIN, 0});
    if (::poll(ended.data(), ended.size(), -1) < 0) continue;  // EINTR on SIGINT or SIGTERM
    for (Job& job : running_jobs) {
      if (!job.index || std::none_of(ended.begin(), ended.end(), [&](const pollfd& p) {
            return p.fd == job.worker->ended_fd() && p.revents != 0;
          }))
        continue;
      const std::size_t index = *job.index;
      const SweepCase& c = cases[index];
      const CaseOutcome outcome = record(c, dir, job.worker->ended());
      groups.finished(index);
      job.index.reset();
      if (outcome == CaseOutcome::kOutputFailed) {
        end_jobs(running_jobs);
        return output_failed(c, dir, err);
      }
      if (outcome != CaseOutcome::kComplete) ++failures;
      ++done;
      progress();
    }
  }
  running_jobs.clear();  // the copies end
  if (terminal) err << "\n";
  if (shard.count == 1) io::write_file(dir / "sweep.csv", sweep_table(plan, dir));
  if (shard.count == 1 && o.plot) make_plots("sweep", dir.string(), err);
  out << (shard.count == 1 ? (dir / "sweep.csv").string() : dir.string()) << ": " << mine
      << " cases, " << failures << " failed\n";
  return kExitOk;
}

}  // namespace occsim::app

// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the benchmark programs share: formatting, timing, machine and revision information, and
// the markdown tables of their reports.

#ifndef DELAUNAY_MESH_BENCHMARK_SUPPORT_H
#define DELAUNAY_MESH_BENCHMARK_SUPPORT_H

// Set by benchmark/CMakeLists.txt; these fallbacks let a program be compiled by hand.
#ifndef DELAUNAY_MESH_DATA_DIR
#define DELAUNAY_MESH_DATA_DIR "data/meshes"
#endif
#ifndef DELAUNAY_MESH_SOURCE_DIR
#define DELAUNAY_MESH_SOURCE_DIR "."
#endif
#ifndef DELAUNAY_MESH_BENCHMARK_BINARY_DIR
#define DELAUNAY_MESH_BENCHMARK_BINARY_DIR "."
#endif
#ifndef DELAUNAY_MESH_BENCHMARK_REVISION
#define DELAUNAY_MESH_BENCHMARK_REVISION "unknown"
#endif
#ifndef DELAUNAY_MESH_BENCHMARK_BUILD_TYPE
#define DELAUNAY_MESH_BENCHMARK_BUILD_TYPE ""
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <cstdlib>
#include <cstring>
#include <iostream>

#include <boost/program_options.hpp>

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace dm_bench {

inline std::string fmt(const char* format, double x)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, x);
  return buf;
}

inline std::string count(std::size_t n) { return std::to_string(n); }

inline std::string cpu_model()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while(std::getline(in, line)) {
    if(line.compare(0, 10, "model name") == 0) {
      const std::size_t colon = line.find(':');
      if(colon != std::string::npos) {
        std::string s = line.substr(colon + 1);
        s.erase(0, s.find_first_not_of(" \t"));
        return s;
      }
    }
  }
  return "unknown";
}

inline std::string first_line_of_command(const std::string& command)
{
  std::string result;
  if(FILE* f = popen(command.c_str(), "r")) {
    char buf[512];
    if(std::fgets(buf, sizeof(buf), f))
      result = buf;
    pclose(f);
  }
  while(!result.empty() && (result.back() == '\n' || result.back() == '\r'))
    result.pop_back();
  return result;
}

inline std::string git_description()
{
  const std::string dir = DELAUNAY_MESH_SOURCE_DIR;
  const std::string head = first_line_of_command("git -C '" + dir + "' log -1 --format='%h %s' 2>/dev/null");
  if(head.empty())
    return "not a git checkout";
  const std::string dirty =
      first_line_of_command("git -C '" + dir + "' status --porcelain -- include 2>/dev/null");
  return "`" + head.substr(0, head.find(' ')) + "` (" + head.substr(head.find(' ') + 1) + ")" +
         (dirty.empty() ? "" : ", with uncommitted changes in include/");
}

inline std::string load_average()
{
  std::ifstream in("/proc/loadavg");
  double a = 0., b = 0., c = 0.;
  if(in >> a >> b >> c)
    return fmt("%.2f", a) + " " + fmt("%.2f", b) + " " + fmt("%.2f", c);
  return "unknown";
}

inline double median(std::vector<double> v)
{
  if(v.empty())
    return 0.;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline std::string memory_total()
{
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0.;
  while(in >> key >> kb) {
    if(key == "MemTotal:")
      return fmt("%.1f GiB", kb / (1024. * 1024.));
    std::string rest;
    std::getline(in, rest);
  }
  return "unknown";
}

inline std::string ms(double seconds)
{
  const double v = seconds * 1e3;
  if(v >= 100.)
    return fmt("%.0f", v);
  if(v >= 10.)
    return fmt("%.1f", v);
  if(v >= 1.)
    return fmt("%.2f", v);
  return fmt("%.3f", v);
}

inline double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline std::string ratio(double x) { return std::isfinite(x) ? fmt(x >= 100. ? "%.0f" : "%.2f", x) : "–"; }

inline double safe_ratio(double a, double b) { return b > 0. ? a / b : std::numeric_limits<double>::quiet_NaN(); }

inline std::string utc_date()
{
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

struct Table
{
  std::vector<std::string> header;
  std::vector<std::vector<std::string> > rows;

  void print(std::ostream& out) const
  {
    out << "|";
    for(const std::string& h : header)
      out << " " << h << " |";
    out << "\n|";
    for(std::size_t i = 0; i < header.size(); ++i)
      out << (i == 0 ? " :--- |" : " ---: |");
    out << "\n";
    for(const auto& row : rows) {
      out << "|";
      for(const std::string& c : row)
        out << " " << c << " |";
      out << "\n";
    }
    out << "\n";
  }
};

} // namespace dm_bench

// ------------------------------------------------------------------------------------------------
// Added for split_ratio_benchmark, anisotropy_benchmark and scale_benchmark (the programs above do
// not use them): a forked child per measurement, peak memory, a least-squares line, the header of a
// report. In nested namespaces, so that `using namespace dm_bench` does not bring their names
// (`OK`, `run`, ...) next to the older programs' own.

namespace dm_bench {
namespace child {

enum Status { NOT_RUN = 0, OK, EXCEPTION, CRASH, TIMEOUT };

inline const char* status_word(int status)
{
  switch(status) {
    case NOT_RUN: return "not run";
    case OK: return "ok";
    case EXCEPTION: return "EXCEPTION";
    case CRASH: return "CRASH";
    case TIMEOUT: return "TIMEOUT";
  }
  return "?";
}

template <std::size_t N>
void set_message(char (&buffer)[N], const std::string& text)
{
  std::snprintf(buffer, N, "%s", text.c_str());
}

/// Runs `job()` (which returns a `Result`: plain data with `int status` and `char message[N]`) in
/// a forked child process, unless `use_fork` is false, and returns its result through a pipe. A
/// child killed by a signal gives CRASH, one killed by the `timeout_seconds` alarm TIMEOUT.
template <class Result, class Job>
Result run(const Job& job, bool use_fork, int timeout_seconds)
{
  if(!use_fork)
    return job();
  int fds[2];
  if(pipe(fds) != 0) {
    Result r;
    r.status = EXCEPTION;
    set_message(r.message, "pipe() failed");
    return r;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if(pid < 0) {
    close(fds[0]);
    close(fds[1]);
    Result r;
    r.status = EXCEPTION;
    set_message(r.message, "fork() failed");
    return r;
  }
  if(pid == 0) {
    close(fds[0]);
    signal(SIGALRM, SIG_DFL);
    if(timeout_seconds > 0)
      alarm(static_cast<unsigned>(timeout_seconds));
    const Result r = job();
    const char* p = reinterpret_cast<const char*>(&r);
    std::size_t left = sizeof(r);
    while(left > 0) {
      const ssize_t n = write(fds[1], p, left);
      if(n <= 0)
        _exit(2);
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  Result r;
  char* p = reinterpret_cast<char*>(&r);
  std::size_t got = 0;
  while(got < sizeof(r)) {
    const ssize_t n = read(fds[0], p + got, sizeof(r) - got);
    if(n <= 0)
      break;
    got += static_cast<std::size_t>(n);
  }
  close(fds[0]);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  if(got == sizeof(r) && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0)
    return r;
  Result failed;
  if(WIFSIGNALED(wstatus) && WTERMSIG(wstatus) == SIGALRM) {
    failed.status = TIMEOUT;
    set_message(failed.message, "no result within " + std::to_string(timeout_seconds) + " s");
  } else if(WIFSIGNALED(wstatus)) {
    failed.status = CRASH;
    set_message(failed.message, std::string("killed by signal ") + std::to_string(WTERMSIG(wstatus)) + " (" +
                                    strsignal(WTERMSIG(wstatus)) + ")");
  } else {
    failed.status = CRASH;
    set_message(failed.message, "child exited with status " + std::to_string(WEXITSTATUS(wstatus)));
  }
  return failed;
}

/// A field of /proc/self/status in MiB ("VmHWM:", "VmRSS:"), or -1.
inline double proc_status_mib(const std::string& field)
{
  std::ifstream in("/proc/self/status");
  std::string key;
  while(in >> key) {
    if(key == field) {
      double kb = -1.;
      in >> kb;
      return kb / 1024.;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return -1.;
}

/// The peak resident memory of this process so far (VmHWM), in MiB.
inline double peak_memory_mib() { return proc_status_mib("VmHWM:"); }

/// The resident memory of this process now (VmRSS), in MiB.
inline double current_memory_mib() { return proc_status_mib("VmRSS:"); }

/// Resets the peak resident memory (VmHWM) to the current one (Linux >= 4.0); false if refused.
inline bool reset_peak_memory()
{
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.close();
  return bool(out);
}

} // namespace child

/// y = slope * x + intercept, least squares, with the coefficient of determination r2.
struct Linear_fit
{
  double slope = std::numeric_limits<double>::quiet_NaN();
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double r2 = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;
};

inline Linear_fit fit_line(const std::vector<double>& x, const std::vector<double>& y)
{
  Linear_fit f;
  f.n = (std::min)(x.size(), y.size());
  if(f.n < 2)
    return f;
  double mx = 0., my = 0.;
  for(std::size_t i = 0; i < f.n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= double(f.n);
  my /= double(f.n);
  double sxx = 0., sxy = 0., syy = 0.;
  for(std::size_t i = 0; i < f.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if(sxx <= 0.)
    return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r2 = syy > 0. ? (sxy * sxy) / (sxx * syy) : 1.;
  return f;
}

namespace report {

inline int available_cpus()
{
  cpu_set_t set;
  CPU_ZERO(&set);
  if(sched_getaffinity(0, sizeof(set), &set) == 0)
    return CPU_COUNT(&set);
  return static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
}

inline std::string compiler()
{
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("GCC ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

/// The lines every report starts with after its title: how to reproduce it, date, machine, build,
/// revision, this run. `build_type` and `revision` are the configure-time values.
inline void write_run_header(std::ostream& out, const std::string& reproduce, const std::string& date,
                             const std::string& load_before, const std::string& load_after,
                             const std::string& build_type, const std::string& revision,
                             const std::string& cgal_version, const std::string& command_line, double wall_seconds)
{
  out << "Reproduce (from the source directory):\n\n```sh\n" << reproduce << "\n```\n\n";
  out << "- Date: " << date << "\n";
  out << "- Machine: `nproc` = " << available_cpus() << ", CPU: " << cpu_model() << ", memory " << memory_total()
      << "; load average " << load_before << " before, " << load_after << " after the run\n";
  out << "- Build: CGAL " << cgal_version << ", " << compiler()
      << ", CMAKE_BUILD_TYPE=" << (build_type.empty() ? std::string("(empty)") : build_type)
#ifdef NDEBUG
      << " (NDEBUG)"
#else
      << " (**assertions on: not a release build, times are not representative**)"
#endif
      << "\n";
  out << "- Package revision: `" << revision << "` (at configure time; binary compiled " << __DATE__ << " "
      << __TIME__ << "); source tree at run time: " << git_description() << "\n";
  out << "- This run: `" << command_line << "`, " << fmt("%.0f", wall_seconds) << " s in all\n\n";
}

/// Runs gnuplot on `script_path`; false (and a message on stderr) if that fails.
inline bool run_gnuplot(const std::string& script_path)
{
  const std::string command = "gnuplot '" + script_path + "'";
  if(std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "gnuplot failed (%s); is gnuplot installed?\n", command.c_str());
    return false;
  }
  return true;
}

} // namespace report
} // namespace dm_bench

// ------------------------------------------------------------------------------------------------
// The command line of a benchmark program, by Boost.Program_options: the options they share
// (--data DIR, --out FILE.md, --timeout SEC, --no-fork, --help) and each program's own, added with
// `own()` before `parse()`.

namespace dm_bench {

/// How a program words the shared options in its --help (the defaults are those of payoff, scale
/// and voronoi), and whether it has --data at all (its inputs may all be generated).
struct Command_line_wording
{
  bool has_data = true;
  std::string data = "directory of the libcgal-demo meshes";
  std::string out = "also write the markdown report to FILE.md";
  std::string measurement = "one measurement"; ///< what --timeout gives up on
  std::string no_fork = "measure in this process (a crash ends the benchmark)";
};

class Command_line
{
public:
  typedef Command_line_wording Wording;

  std::string data_dir, out_path;
  int timeout;
  bool use_fork = true;
  std::string text; ///< "program --the --arguments", as the report quotes it

  Command_line(const std::string& program, const std::string& default_data_dir, int default_timeout,
               const Wording& wording = Wording())
      : data_dir(default_data_dir), timeout(default_timeout), text(program), options_("Options")
  {
    namespace po = boost::program_options;
    options_.add_options()("help,h", "print this help");
    if(wording.has_data)
      options_.add_options()("data", po::value<std::string>(&data_dir)->value_name("DIR"),
                             (wording.data + " (default " + default_data_dir + ")").c_str());
    options_.add_options()("out", po::value<std::string>(&out_path)->value_name("FILE.md"), wording.out.c_str())(
        "timeout", po::value<int>(&timeout)->value_name("SEC"),
        ("give up on " + wording.measurement + " after SEC seconds (default " + std::to_string(default_timeout) +
         ", 0: never)")
            .c_str())("no-fork", wording.no_fork.c_str());
  }

  /// The program's own options: `own()("name", po::value<T>(&x), "what")...`.
  boost::program_options::options_description_easy_init own() { return options_.add_options(); }

  /// Accept positional arguments (into `positional`), shown in the usage as `what` and, if
  /// `description` is given, explained under the options.
  void accept_positional(const std::string& what, const std::string& description = std::string())
  {
    positional_usage_ = " " + what;
    if(!description.empty())
      positional_help_ = "  " + what + "  " + description + "\n";
  }
  std::vector<std::string> positional;

  /// Whether an option without value (a switch) was given.
  bool has(const std::string& name) const { return values_.count(name) != 0; }

  /// Parses `argv`; prints the usage and exits (0 for --help, 1 on an error) unless it is valid.
  void parse(int argc, char** argv)
  {
    namespace po = boost::program_options;
    for(int i = 1; i < argc; ++i)
      text += std::string(" ") + argv[i];
    po::options_description all;
    all.add(options_);
    po::positional_options_description in_order;
    if(!positional_usage_.empty()) {
      all.add_options()("positional", po::value<std::vector<std::string> >(&positional));
      in_order.add("positional", -1);
    }
    try {
      po::store(po::command_line_parser(argc, argv)
                    .options(all)
                    .positional(in_order)
                    .style(po::command_line_style::unix_style & ~po::command_line_style::allow_guessing)
                    .run(),
                values_);
      po::notify(values_);
    } catch(const po::error& e) {
      std::cerr << argv[0] << ": " << e.what() << "\nusage: " << argv[0] << " [options]" << positional_usage_ << "\n"
                << options_ << positional_help_;
      std::exit(1);
    }
    if(has("help")) {
      std::cout << "usage: " << argv[0] << " [options]" << positional_usage_ << "\n" << options_ << positional_help_;
      std::exit(0);
    }
    use_fork = !has("no-fork");
  }

private:
  boost::program_options::options_description options_;
  boost::program_options::variables_map values_;
  std::string positional_usage_, positional_help_;
};

} // namespace dm_bench

#endif // DELAUNAY_MESH_BENCHMARK_SUPPORT_H

// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the benchmark programs share: formatting, timing, machine and revision information, and
// the markdown tables of their reports.

#ifndef DELAUNAY_MESH_BENCHMARK_SUPPORT_H
#define DELAUNAY_MESH_BENCHMARK_SUPPORT_H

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

#endif // DELAUNAY_MESH_BENCHMARK_SUPPORT_H

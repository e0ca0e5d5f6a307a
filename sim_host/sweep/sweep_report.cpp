#include "sweep/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <utility>

namespace skid::sim {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool to_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

/// Failure reasons are free text: no commas or line breaks in a CSV cell.
std::string cell(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  return s;
}

constexpr const char* kFigureColumns = "rms_x_m,rms_y_m,rms_theta_rad,rms_position_m,peak_abs_F1_n,peak_abs_F2_nm";

}  // namespace

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::string sweep_csv(const SweepMeta& meta, const std::vector<SweepRow>& rows) {
  std::string out;
  for (const auto& l : meta.lines) out += "# " + l + "\n";
  out += "run,controller";
  for (const auto& k : meta.keys) out += "," + k;
  out += ",completed,failure,";
  out += kFigureColumns;
  out += "\n";
  for (const auto& r : rows) {
    out += std::to_string(r.run) + "," + r.controller;
    for (double v : r.values) {
      out += ',';
      out += fmt("%.17g", v);
    }
    out += r.completed ? ",1," : ",0,";
    out += cell(r.failure);
    for (double v : {r.rms[0], r.rms[1], r.rms[2], r.rms_position_m, r.peak_F1_n, r.peak_F2_nm}) {
      out += ',';
      out += fmt("%.9g", v);
    }
    out += "\n";
  }
  return out;
}

std::string parse_sweep_csv(const std::string& text, SweepMeta& meta, std::vector<SweepRow>& rows) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool have_columns = false;
  std::size_t n_keys = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    if (!have_columns && line.rfind("# ", 0) == 0) {
      meta.lines.push_back(line.substr(2));
      continue;
    }
    const std::vector<std::string> c = split(line, ',');
    if (!have_columns) {
      if (c.size() < 10 || c[0] != "run" || c[1] != "controller") return "line " + std::to_string(n) + ": not a sweep CSV's column line";
      n_keys = c.size() - 10;
      meta.keys.assign(c.begin() + 2, c.begin() + 2 + static_cast<long>(n_keys));
      have_columns = true;
      continue;
    }
    if (c.size() != n_keys + 10) return "line " + std::to_string(n) + ": " + std::to_string(c.size()) + " cells, expected " + std::to_string(n_keys + 10);
    SweepRow r;
    double v = 0;
    if (!to_double(c[0], v) || v < 0 || v != std::floor(v)) return "line " + std::to_string(n) + ": bad run index '" + c[0] + "'";
    r.run = static_cast<std::uint64_t>(v);
    r.controller = c[1];
    for (std::size_t k = 0; k < n_keys; ++k) {
      if (!to_double(c[2 + k], v)) return "line " + std::to_string(n) + ": bad value '" + c[2 + k] + "'";
      r.values.push_back(v);
    }
    const std::size_t f = 2 + n_keys;
    if (c[f] != "0" && c[f] != "1") return "line " + std::to_string(n) + ": completed must be 0 or 1";
    r.completed = c[f] == "1";
    r.failure = c[f + 1];
    double* figs[] = {&r.rms[0], &r.rms[1], &r.rms[2], &r.rms_position_m, &r.peak_F1_n, &r.peak_F2_nm};
    for (std::size_t k = 0; k < 6; ++k)
      if (!to_double(c[f + 2 + k], *figs[k])) return "line " + std::to_string(n) + ": bad figure '" + c[f + 2 + k] + "'";
    rows.push_back(r);
  }
  if (!have_columns) return "no column line";
  return "";
}

std::string missing_rows(const SweepMeta& meta, const std::vector<SweepRow>& rows) {
  if (meta.lines.empty()) return "no header line with the sweep's command";
  const std::vector<std::string> words = split(meta.lines[0], ' ');
  double runs = -1;
  std::string controller_text;
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {
    if (words[i] == "--runs" && !(to_double(words[i + 1], runs) && runs >= 1 && runs <= 1e9 && runs == std::floor(runs)))
      runs = -1;  // 1e9: the bound of `skid-sim sweep --runs`
    if (words[i] == "--controller") controller_text = words[i + 1];
  }
  const std::vector<std::string> controllers = controller_text.empty() ? std::vector<std::string>{}
                                                                        : split(controller_text, ',');
  if (runs < 1 || controllers.empty()) return "the header's command names no --runs N and --controller C";
  const auto n = static_cast<std::uint64_t>(runs);
  std::set<std::pair<std::uint64_t, std::string>> have;
  for (const SweepRow& r : rows) {
    if (std::find(controllers.begin(), controllers.end(), r.controller) == controllers.end() || r.run >= n)
      return "run " + std::to_string(r.run) + " with " + r.controller + " is not of the sweep (--runs " +
             std::to_string(n) + " --controller " + controller_text + ")";
    have.insert({r.run, r.controller});
  }
  const std::uint64_t total = n * controllers.size();
  if (have.size() == total) return "";
  // The first three missing by run and controller; the scan ends after them, whatever n is.
  std::string first;
  int listed = 0;
  for (std::uint64_t i = 0; i < n && listed < 3; ++i)
    for (const std::string& c : controllers)
      if (listed < 3 && have.count({i, c}) == 0)
        first += std::string(listed++ > 0 ? ", " : "") + "run " + std::to_string(i) + " with " + c;
  const std::uint64_t missing = total - have.size();
  return "the rows are " + std::to_string(have.size()) + " of the sweep's " + std::to_string(total) + " (" +
         std::to_string(n) + " runs x " + std::to_string(controllers.size()) + " controllers); missing " + first +
         (missing > 3 ? " and " + std::to_string(missing - 3) + " more" : "");
}

std::string sweep_summary_csv(const std::vector<SweepRow>& rows) {
  std::vector<std::string> order;
  for (const auto& r : rows)
    if (std::find(order.begin(), order.end(), r.controller) == order.end()) order.push_back(r.controller);
  std::string out = "controller,runs,failed,failure_rate,figure,p50,p95,max\n";
  for (const auto& c : order) {
    std::vector<double> fig[4];
    std::size_t runs = 0, failed = 0;
    for (const auto& r : rows) {
      if (r.controller != c) continue;
      ++runs;
      if (!r.completed) {
        ++failed;
        continue;
      }
      for (int k = 0; k < 3; ++k) fig[k].push_back(r.rms[k]);
      fig[3].push_back(r.rms_position_m);
    }
    const char* names[] = {"rms_x_m", "rms_y_m", "rms_theta_rad", "rms_position_m"};
    for (int k = 0; k < 4; ++k) {
      const double mx = fig[k].empty() ? 0 : *std::max_element(fig[k].begin(), fig[k].end());
      out += c + "," + std::to_string(runs) + "," + std::to_string(failed) + "," +
             fmt("%.6g", runs == 0 ? 0.0 : static_cast<double>(failed) / static_cast<double>(runs)) + "," + names[k] + "," +
             fmt("%.9g", percentile(fig[k], 0.5)) + "," + fmt("%.9g", percentile(fig[k], 0.95)) + "," + fmt("%.9g", mx) + "\n";
    }
  }
  return out;
}

void sort_rows(std::vector<SweepRow>& rows, const std::vector<std::string>& order) {
  auto rank = [&](const std::string& c) {
    const auto it = std::find(order.begin(), order.end(), c);
    return static_cast<std::size_t>(it - order.begin());
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const SweepRow& a, const SweepRow& b) {
    return a.run != b.run ? a.run < b.run : rank(a.controller) < rank(b.controller);
  });
}

}  // namespace skid::sim

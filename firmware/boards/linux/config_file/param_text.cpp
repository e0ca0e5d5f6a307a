#include "config_file/param_text.hpp"

#include <charconv>
#include <cmath>

namespace skid::config_file {

using config::Param;
using config::ParamTable;
using config::ParamType;

std::string format_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip representation
  std::string s(buf, r.ptr);
  // "5e-04" -> "5.0e-04": a float to every YAML reader (YAML 1.1 wants a dot and a signed exponent).
  const std::size_t e = s.find('e');
  if (e != std::string::npos && s.find('.') == std::string::npos) s.insert(e, ".0");
  return s;
}

namespace {

std::string format_value(const Param& p, double v) {
  if (p.integral && std::isfinite(v) && std::fabs(v) < 9.0e15) return std::to_string(static_cast<long long>(v));
  return format_number(v);
}

}  // namespace

std::string error_path(const config::ConfigError& e) {
  char buf[256];
  const std::size_t n = e.write_path(buf, sizeof buf);
  if (n < sizeof buf) return std::string(buf, n);
  std::string big(n + 1, '\0');
  e.write_path(big.data(), big.size());
  big.resize(n);
  return big;
}

std::string allowed_with_rule(const Param& p) {
  std::string s = p.allowed;
  if (p.rule != nullptr) s += std::string("; ") + p.rule;
  return s;
}

std::string condition_text(const ParamTable& table, const Param& p) {
  if (p.when_key == nullptr) return "";
  const Param* sibling = table.entry(p.when_key);
  std::vector<std::string> names;
  for (unsigned i = 0; i < 32; ++i) {
    if (((p.when_mask >> i) & 1u) == 0) continue;
    names.push_back(sibling != nullptr && sibling->choices != nullptr && i < sibling->choice_count
                        ? sibling->choices[i]
                        : std::to_string(i));
  }
  std::string s = std::string(p.when_key) + ": ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

namespace {

std::string list_text(const Param& p, const void* o, int first, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    if (i > 0) s += ", ";
    s += format_value(p, p.get(o, first + i));
  }
  return s + "]";
}

}  // namespace

std::string file_value(const Param& p, const void* o) {
  switch (p.type) {
    case ParamType::kNumber:
    case ParamType::kInteger:
      return format_value(p, p.get(o, 0));
    case ParamType::kBoolean:
      return p.get(o, 0) != 0.0 ? "true" : "false";
    case ParamType::kChoice: {
      const double v = p.get(o, 0);
      return v >= 0 && v < p.choice_count ? p.choices[static_cast<int>(v)] : format_number(v);
    }
    case ParamType::kText:
      return p.get_text(o);
    case ParamType::kList: {
      const int n = config::list_count(p, o);
      if (p.columns == 1) return list_text(p, o, 0, n);
      std::string s = "[";
      for (int i = 0; i < n; ++i) s += (i > 0 ? ", " : "") + list_text(p, o, i * p.columns, p.columns);
      return s + "]";
    }
    case ParamType::kMatrix: {
      const int n = p.columns;
      bool diagonal = true;
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
          if (r != c && p.get(o, r * n + c) != 0.0) diagonal = false;
      if (diagonal) {
        std::string s = "[";
        for (int r = 0; r < n; ++r) s += (r > 0 ? ", " : "") + format_number(p.get(o, r * n + r));
        return s + "]";
      }
      std::string s = "[";
      for (int r = 0; r < n; ++r) s += (r > 0 ? ", " : "") + list_text(p, o, r * n, n);
      return s + "]";
    }
    case ParamType::kSection:
      return "";
  }
  return "";
}

namespace {

void walk(const ParamTable& table, void* owner, bool all, const std::string& prefix, bool applies,
          const std::string& condition, const Param* section, std::vector<ParamLeaf>& out) {
  for (const Param& p : table) {
    const bool here = applies && config::applies(table, p, owner);
    if (!here && !all) continue;
    const std::string cond = p.when_key != nullptr ? condition_text(table, p) : condition;
    if (p.type == ParamType::kSection) {
      void* sub = p.sub(owner);
      if (p.inlined)
        walk(*p.table, sub, all, prefix, here, cond, section, out);
      else
        walk(*p.table, sub, all, prefix + p.key + ".", here, cond, &p, out);
      continue;
    }
    out.push_back({prefix + p.key, &p, owner, &table, here, cond, section});
  }
}

}  // namespace

std::vector<ParamLeaf> param_leaves(const ParamTable& table, void* object, bool all) {
  std::vector<ParamLeaf> out;
  walk(table, object, all, "", true, "", nullptr, out);
  return out;
}

}  // namespace skid::config_file

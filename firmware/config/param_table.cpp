#include "config/param_table.hpp"

namespace skid::config {
namespace {

bool is_whole(double v) { return v == static_cast<double>(static_cast<long long>(v)); }

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
}

ConfigError entry_error(const Param& p) { return {p.key, p.allowed}; }

ConfigError check_list(const Param& p, const void* o) {
  if (p.given != nullptr && !p.given(o)) return {};
  const int n = list_count(p, o);
  if (n < p.min_count || n > p.max_count) return entry_error(p);
  for (int i = 0; i < n * p.columns; ++i) {
    const int column = i % p.columns;
    const Interval& range = p.column_info != nullptr ? p.column_info[column].range : p.range;
    const double v = p.get(o, i);
    if (!range.contains(v) || (p.integral && !is_whole(v))) {
      ConfigError e = entry_error(p);
      e.index = i / p.columns;
      if (p.column_info != nullptr) e.member = p.column_info[column].key;
      return e;
    }
  }
  return {};
}

ConfigError check_matrix(const Param& p, const void* o) {
  const int n = p.columns;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double v = p.get(o, r * n + c);
      const bool bad = r == c ? !p.range.contains(v) : (p.diagonal ? v != 0.0 : !Interval{}.contains(v));
      if (!bad) continue;
      ConfigError e = entry_error(p);
      e.index = r;
      if (!(p.diagonal && r == c)) e.index2 = c;  // a diagonal matrix is written as the list of its diagonal
      return e;
    }
  }
  return {};
}

ConfigError check_text(const Param& p, const void* o) {
  const char* s = p.get_text(o);
  const std::size_t n = std::strlen(s);
  if (p.text_capacity > 0 && n + 1 > p.text_capacity) return entry_error(p);
  if (p.identifier) {
    if (n == 0) return entry_error(p);
    for (std::size_t i = 0; i < n; ++i)
      if (!is_name_char(s[i])) return entry_error(p);
  }
  return {};
}

ConfigError check_entry(const Param& p, const void* o) {
  switch (p.type) {
    case ParamType::kNumber:
      return p.range.contains(p.get(o, 0)) ? ConfigError{} : entry_error(p);
    case ParamType::kInteger: {
      const double v = p.get(o, 0);
      return p.range.contains(v) && is_whole(v) ? ConfigError{} : entry_error(p);
    }
    case ParamType::kBoolean:
      return {};
    case ParamType::kChoice: {
      const double v = p.get(o, 0);
      return v >= 0.0 && v < static_cast<double>(p.choice_count) ? ConfigError{} : entry_error(p);
    }
    case ParamType::kText:
      return check_text(p, o);
    case ParamType::kList:
      return check_list(p, o);
    case ParamType::kMatrix:
      return check_matrix(p, o);
    case ParamType::kSection: {
      const void* sub = p.sub(const_cast<void*>(o));
      const ConfigError e = p.check != nullptr ? p.check(sub) : check_params(*p.table, sub);
      return p.inlined ? e : e.in_section(p.key);
    }
  }
  return entry_error(p);
}

bool same_key(const char* key, const char* s, std::size_t n) {
  return std::strncmp(key, s, n) == 0 && key[n] == '\0';
}

/// Parses "[digits]" at s; advances s; -1 if there is none or it is malformed (malformed sets *bad).
int parse_index(const char*& s, bool* bad) {
  if (*s != '[') return -1;
  ++s;
  int v = 0;
  bool any = false;
  while (*s >= '0' && *s <= '9') {
    v = v * 10 + (*s++ - '0');
    any = true;
    if (v > 1000000) break;
  }
  if (!any || *s != ']') {
    *bad = true;
    return -1;
  }
  ++s;
  return v;
}

}  // namespace

const Param* ParamTable::entry(const char* key, std::size_t length) const {
  for (const Param& p : *this)
    if (!p.inlined && same_key(p.key, key, length)) return &p;
  return nullptr;
}

bool applies(const ParamTable& table, const Param& p, const void* owner) {
  if (p.when_key == nullptr) return true;
  const Param* sibling = table.entry(p.when_key);
  if (sibling == nullptr || sibling->get == nullptr) return false;
  const double v = sibling->get(owner, 0);
  if (!(v >= 0.0 && v < 32.0)) return false;
  return ((p.when_mask >> static_cast<unsigned>(v)) & 1u) != 0;
}

ConfigError check_params(const ParamTable& table, const void* object) {
  for (const Param& p : table) {
    if (!applies(table, p, object)) continue;
    const ConfigError e = check_entry(p, object);
    if (!e.ok()) return e;
  }
  return {};
}

ConfigError rule_violation(const ParamTable& table, const char* key, int index, int index2) {
  const Param* p = table.entry(key);
  ConfigError e{key, p != nullptr && p->rule != nullptr ? p->rule : "a value that satisfies the struct's rules"};
  e.index = index;
  e.index2 = index2;
  return e;
}

int list_count(const Param& p, const void* owner) {
  if (p.count != nullptr) return p.count(owner);
  int n = p.max_count;
  while (n > p.min_count && p.get(owner, n - 1) == 0.0) --n;
  return n;
}

int value_count(const Param& p, const void* owner) {
  switch (p.type) {
    case ParamType::kNumber:
    case ParamType::kInteger:
    case ParamType::kBoolean:
    case ParamType::kChoice:
      return 1;
    case ParamType::kList:
      return list_count(p, owner) * p.columns;
    case ParamType::kMatrix:
      return p.columns * p.columns;
    case ParamType::kText:
    case ParamType::kSection:
      return 0;
  }
  return 0;
}

int ParamRef::size() const {
  if (param == nullptr) return 0;
  return index >= 0 ? 1 : value_count(*param, owner);
}

double ParamRef::get(int i) const { return param->get(owner, index >= 0 ? index : i); }

void ParamRef::set(int i, double v) const { param->set(owner, index >= 0 ? index : i, v); }

namespace {

ParamRef find_leaf(const Param* p, void* owner, const char* s);

/// path s within table on owner: every entry named by its first segment is tried (the same section key may
/// come from two tables, e.g. a scenario's timing.substep_s beside the robot's timing.rate_hz).
ParamRef find_in(const ParamTable& table, void* owner, const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0' && s[n] != '.' && s[n] != '[') ++n;
  for (const Param& p : table) {
    if (p.inlined) {
      if (!applies(table, p, owner)) continue;
      if (const ParamRef r = find_in(*p.table, p.sub(owner), s)) return r;
      continue;
    }
    if (!same_key(p.key, s, n)) continue;
    if (s[n] == '.' && p.type == ParamType::kSection) {
      if (const ParamRef r = find_in(*p.table, p.sub(owner), s + n + 1)) return r;
      continue;
    }
    if (const ParamRef r = find_leaf(&p, owner, s + n)) return r;
  }
  return {};
}

/// The entry p itself, or an element of it by the suffix s ("", "[i]", "[i][j]", "[i].column").
ParamRef find_leaf(const Param* p, void* owner, const char* s) {
  bool bad = false;
  const int i = parse_index(s, &bad);
  const int j = parse_index(s, &bad);
  int column = j;
  if (*s == '.' && i >= 0 && j < 0 && p->column_info != nullptr) {  // "waypoints[2].t_s"
    ++s;
    for (int c = 0; c < p->columns; ++c)
      if (std::strcmp(p->column_info[c].key, s) == 0) column = c;
    if (column < 0) return {};
    s += std::strlen(s);
  }
  if (bad || *s != '\0') return {};
  ParamRef r{p, owner, -1};
  if (i < 0) return r;
  if (p->type == ParamType::kMatrix) {
    const int dim = p->columns;
    if (i >= dim || column >= dim) return {};
    r.index = column < 0 ? i * dim + i : i * dim + column;  // Kp[i]: the diagonal entry
  } else if (p->type == ParamType::kList) {
    if (column >= p->columns || (p->columns > 1 && column < 0)) return {};
    r.index = i * p->columns + (column < 0 ? 0 : column);
  } else {
    return {};
  }
  // A fixed-size list (polynomial coefficients) has every entry up to its capacity, zeros included.
  const int values = p->type == ParamType::kList && p->count == nullptr ? p->max_count * p->columns : value_count(*p, owner);
  if (r.index >= values) return {};
  return r;
}

}  // namespace

ParamRef find_param(const ParamTable& table, void* object, const char* path) {
  return find_in(table, object, path);
}

}  // namespace skid::config

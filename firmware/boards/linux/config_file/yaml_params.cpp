#include "config_file/yaml_params.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "config_file/param_text.hpp"

namespace skid::config_file {
namespace {

using config::Param;
using config::ParamTable;
using config::ParamType;

int line_number(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const YAML::Mark m = n.Mark();
  return m.line < 0 ? 0 : m.line + 1;
}

std::string line_suffix(int line) { return line > 0 ? " (line " + std::to_string(line) + ")" : ""; }

[[noreturn]] void fail(const std::string& file, const std::string& path, const std::string& what, const YAML::Node& n) {
  throw ConfigFileError((file.empty() ? "" : file + ": ") + (path.empty() ? std::string("document") : path) + ": " +
                        what + line_suffix(line_number(n)));
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

bool present(const YAML::Node& n) { return n.IsDefined() && !n.IsNull(); }

/// An inline section on the way to an entry, whose condition must hold too.
struct Guard {
  const ParamTable* table;
  const Param* param;
  const void* owner;
};

/// One key of a mapping level: an entry of one of the level's tables.
struct Slot {
  const Param* p;
  const ParamTable* table;  ///< the table holding p (its siblings decide its condition)
  void* owner;
  unsigned scope;
  std::vector<Guard> guards;
  std::string condition;    ///< "type: bump" where it applies only so
};

struct Root {
  const ParamTable* table;
  void* owner;
  unsigned scope;
};

struct LevelNode {
  YAML::Node node;
  const YamlSource* src;
};

unsigned scope_bit(unsigned scope) { return 1u << scope; }

void collect(const ParamTable& t, void* owner, unsigned scope, const std::vector<Guard>& guards,
             const std::string& condition, std::vector<Slot>& out) {
  for (const Param& p : t) {
    const unsigned s = p.scope != 0 ? p.scope : scope;
    const std::string c = p.when_key != nullptr ? condition_text(t, p) : condition;
    if (p.type == ParamType::kSection && p.inlined) {
      std::vector<Guard> g = guards;
      g.push_back({&t, &p, owner});
      collect(*p.table, p.sub(owner), s, g, c, out);
    } else {
      out.push_back({&p, &t, owner, s, guards, c});
    }
  }
}

bool slot_applies(const Slot& s) {
  for (const Guard& g : s.guards)
    if (!config::applies(*g.table, *g.param, g.owner)) return false;
  return config::applies(*s.table, *s.p, s.owner);
}

class Reader {
 public:
  explicit Reader(KeyLocations& where) : where_(where) {}

  void level(const std::vector<Root>& roots, const std::vector<LevelNode>& nodes, const std::string& path) {
    std::vector<Slot> slots;
    for (const Root& r : roots) collect(*r.table, r.owner, r.scope, {}, "", slots);
    std::vector<std::string> order;
    std::map<std::string, std::vector<const Slot*>> groups;
    for (const Slot& s : slots) {
      auto [it, inserted] = groups.try_emplace(s.p->key);
      if (inserted) order.push_back(s.p->key);
      it->second.push_back(&s);
    }
    auto in_scope = [&](const std::vector<const Slot*>& group, const YamlSource& src) {
      for (const Slot* s : group)
        if ((scope_bit(s->scope) & src.scopes) != 0) return true;
      return false;
    };
    for (const LevelNode& ln : nodes) {
      std::map<std::string, int> seen;  // a key twice in one mapping (YAML readers keep the first)
      for (const auto& kv : ln.node) {
        const std::string key = kv.first.Scalar();
        if (const auto [it, fresh] = seen.emplace(key, line_number(kv.first)); !fresh)
          fail(ln.src->file, join(path, key), "given twice in this mapping, first at line " + std::to_string(it->second),
               kv.first);
        const auto it = groups.find(key);
        if (it != groups.end() && in_scope(it->second, *ln.src)) continue;
        std::string list;
        for (const std::string& k : order)
          if (in_scope(groups[k], *ln.src)) list += (list.empty() ? "" : ", ") + k;
        fail(ln.src->file, join(path, key), "unknown key; allowed keys here: " + list, kv.first);
      }
    }
    const std::string main_file = nodes.empty() ? std::string() : nodes.front().src->file;
    for (const std::string& key : order) {
      const std::vector<const Slot*>& group = groups[key];
      const std::string kp = join(path, key);
      std::vector<LevelNode> given;
      for (const LevelNode& ln : nodes) {
        const YAML::Node n = ln.node[key];
        if (present(n) && in_scope(group, *ln.src)) given.push_back({n, ln.src});
      }
      if (group.front()->p->type == ParamType::kSection) {
        section(group, given, kp, main_file);
      } else {
        if (group.size() != 1) throw std::logic_error("parameter tables: key " + kp + " is not unique");
        leaf(*group.front(), given, kp, main_file);
      }
    }
  }

 private:
  void record(const std::string& path, const LevelNode& ln) { where_[path] = {ln.src->file, line_number(ln.node)}; }

  void section(const std::vector<const Slot*>& group, const std::vector<LevelNode>& given, const std::string& kp,
               const std::string& main_file) {
    std::vector<Root> roots;
    bool required = false;
    for (const Slot* s : group) {
      if (s->p->type != ParamType::kSection) throw std::logic_error("parameter tables: key " + kp + " is not unique");
      required = required || s->p->required;
      if (slot_applies(*s)) {
        roots.push_back({s->p->table, s->p->sub(s->owner), s->scope});
      } else if (!given.empty()) {
        fail(given.front().src->file, kp, "only allowed with " + s->condition, given.front().node);
      }
    }
    if (given.empty()) {
      if (required) fail(main_file, kp, "missing; must be a mapping", YAML::Node());
      return;
    }
    for (const LevelNode& g : given)
      if (!g.node.IsMap()) fail(g.src->file, kp, "expected a mapping of keys to values", g.node);
    record(kp, given.front());
    level(roots, given, kp);
  }

  void leaf(const Slot& s, const std::vector<LevelNode>& given, const std::string& kp, const std::string& main_file) {
    const Param& p = *s.p;
    if (!slot_applies(s)) {
      if (!given.empty()) fail(given.front().src->file, kp, "only allowed with " + s.condition, given.front().node);
      return;
    }
    if (given.size() > 1) {
      std::string where;
      for (std::size_t i = 0; i < given.size(); ++i)
        where += (i > 0 ? " and in " : "in ") + given[i].src->file + line_suffix(line_number(given[i].node));
      throw ConfigFileError(given.front().src->file + ": " + kp + ": given twice, " + where +
                            "; give it in one place");
    }
    if (given.empty()) {
      if (p.required) fail(main_file, kp, "missing; must be " + allowed_with_rule(p), YAML::Node());
      return;
    }
    const LevelNode& g = given.front();
    record(kp, g);
    value(p, s.owner, g, kp);
  }

  double number(const Param& p, const config::Interval& range, const YAML::Node& n, const std::string& file,
                const std::string& path) {
    const std::string allowed = range.bounded() ? range.text : "a finite number";
    if (!n.IsScalar()) fail(file, path, "expected a number; must be " + allowed, n);
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(file, path, "'" + n.Scalar() + "' is not a number; must be " + allowed, n);
    }
    if (p.integral) {
      if (!(std::isfinite(v) && v == std::floor(v)))
        fail(file, path, "'" + n.Scalar() + "' is not a whole number; must be " + std::string(p.allowed), n);
      // Integers are range-checked here, before they are stored in a narrower member.
      if (!range.contains(v))
        fail(file, path, "must be " + std::string(p.allowed) + "; got " + format_number(v), n);
    }
    return v;
  }

  void value(const Param& p, void* owner, const LevelNode& g, const std::string& kp) {
    const YAML::Node& n = g.node;
    const std::string& file = g.src->file;
    const std::string allowed = allowed_with_rule(p);
    switch (p.type) {
      case ParamType::kNumber:
      case ParamType::kInteger:
        p.set(owner, 0, number(p, p.range, n, file, kp));
        return;
      case ParamType::kBoolean: {
        bool b = false;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) fail(file, kp, "expected true or false", n);
        p.set(owner, 0, b ? 1.0 : 0.0);
        return;
      }
      case ParamType::kChoice: {
        if (n.IsScalar()) {
          for (int i = 0; i < p.choice_count; ++i) {
            if (n.Scalar() == p.choices[i]) {
              p.set(owner, 0, static_cast<double>(i));
              return;
            }
          }
          fail(file, kp, "'" + n.Scalar() + "' is not allowed; must be " + allowed, n);
        }
        fail(file, kp, "expected a name; must be " + allowed, n);
      }
      case ParamType::kText:
        if (!n.IsScalar()) fail(file, kp, "expected a text; must be " + allowed, n);
        if (!p.set_text(owner, n.Scalar().data(), n.Scalar().size())) fail(file, kp, "must be " + allowed, n);
        return;
      case ParamType::kList:
        list(p, owner, g, kp);
        return;
      case ParamType::kMatrix:
        matrix(p, owner, g, kp);
        return;
      case ParamType::kSection:
        break;
    }
    throw std::logic_error("parameter tables: " + kp + " has no value");
  }

  void list(const Param& p, void* owner, const LevelNode& g, const std::string& kp) {
    const YAML::Node& n = g.node;
    const std::string& file = g.src->file;
    if (!n.IsSequence()) fail(file, kp, "expected a list; must be " + std::string(p.allowed), n);
    const int count = static_cast<int>(n.size());
    if (count < p.min_count || count > p.max_count || !p.resize(owner, count))
      fail(file, kp, "has " + std::to_string(count) + " entries; must be " + std::string(p.allowed), n);
    for (int i = 0; i < count; ++i) {
      const std::string ep = kp + "[" + std::to_string(i) + "]";
      const YAML::Node e = n[static_cast<std::size_t>(i)];
      where_[ep] = {file, line_number(e)};
      if (p.columns == 1) {
        p.set(owner, i, number(p, p.range, e, file, ep));
        continue;
      }
      if (!e.IsSequence() || e.size() != p.columns) {
        std::string shape = "[";
        for (int c = 0; c < p.columns; ++c) shape += (c > 0 ? ", " : "") + std::string(p.column_info[c].key);
        fail(file, ep, "expected " + shape + "]", e);
      }
      for (int c = 0; c < p.columns; ++c)
        p.set(owner, i * p.columns + c,
              number(p, p.column_info[c].range, e[static_cast<std::size_t>(c)], file, ep + "[" + std::to_string(c) + "]"));
    }
    if (p.set_given != nullptr) p.set_given(owner, true);
  }

  void matrix(const Param& p, void* owner, const LevelNode& g, const std::string& kp) {
    const YAML::Node& n = g.node;
    const std::string& file = g.src->file;
    const int dim = p.columns;
    const std::string d = std::to_string(dim);
    const std::string shape = "expected a list of " + d + " diagonal entries or a " + d + "x" + d + " list of rows";
    if (!n.IsSequence() || n.size() != static_cast<std::size_t>(dim)) fail(file, kp, shape, n);
    const bool rows = n[0].IsSequence();
    for (int r = 0; r < dim; ++r) {
      const YAML::Node row = n[static_cast<std::size_t>(r)];
      const std::string rp = kp + "[" + std::to_string(r) + "]";
      if (rows != row.IsSequence() || (rows && row.size() != static_cast<std::size_t>(dim))) fail(file, kp, shape, n);
      for (int c = 0; c < dim; ++c) {
        double v = 0;
        if (rows)
          v = number(p, config::Interval{}, row[static_cast<std::size_t>(c)], file, rp + "[" + std::to_string(c) + "]");
        else if (r == c)
          v = number(p, config::Interval{}, row, file, rp);
        p.set(owner, r * dim + c, v);
      }
    }
  }

  KeyLocations& where_;
};

bool plain_text(const std::string& s) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
          c == '.' || c == '/'))
      return false;
  return s[0] != '-' && s[0] != '.';
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// The applicable entries of one mapping level, inline sections flattened.
struct Entry {
  const Param* p;
  const void* owner;
};

void applicable(const ParamTable& t, const void* o, std::vector<Entry>& out) {
  for (const Param& p : t) {
    if (!config::applies(t, p, o)) continue;
    if (p.type == ParamType::kSection && p.inlined)
      applicable(*p.table, p.sub(const_cast<void*>(o)), out);
    else
      out.push_back({&p, o});
  }
}

void write_level(const std::vector<Entry>& entries, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::vector<bool> done(entries.size(), false);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (done[i]) continue;
    const Param& p = *entries[i].p;
    const void* o = entries[i].owner;
    if (p.type == ParamType::kSection) {
      // Sections of one key from several tables (a scenario's timing beside the robot's) are one mapping.
      std::vector<Entry> inner;
      for (std::size_t j = i; j < entries.size(); ++j) {
        if (entries[j].p->type != ParamType::kSection || std::string(entries[j].p->key) != p.key) continue;
        done[j] = true;
        applicable(*entries[j].p->table, entries[j].p->sub(const_cast<void*>(entries[j].owner)), inner);
      }
      out += pad + p.key + ":\n";
      write_level(inner, indent + 2, out);
      continue;
    }
    if (p.given != nullptr && !p.given(o)) continue;
    std::string v = file_value(p, o);
    if (p.type == ParamType::kText && v.empty() && !p.required) continue;  // an optional text not given
    if (p.type == ParamType::kText && !plain_text(v)) v = quoted(v);
    out += pad + p.key + ": " + v + "\n";
  }
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigFileError(file + ": not valid YAML: " + e.what());
  }
}

YAML::Node load_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigFileError(path + ": cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigFileError(path + ": cannot read the file");
  return parse_yaml(ss.str(), path);
}

KeyLocations read_params(const ParamTable& table, void* object, const std::vector<YamlSource>& sources) {
  KeyLocations where;
  std::vector<LevelNode> nodes;
  for (const YamlSource& s : sources) {
    if (!s.root.IsMap()) fail(s.file, "", "expected a mapping of keys to values", s.root);
    nodes.push_back({s.root, &s});
  }
  Reader(where).level({{&table, object, 0}}, nodes, "");
  return where;
}

const KeyLocation* locate(const KeyLocations& where, const std::string& path) {
  std::string p = path;
  while (!p.empty()) {
    const auto it = where.find(p);
    if (it != where.end()) return &it->second;
    const std::size_t bracket = p.rfind('[');
    const std::size_t dot = p.rfind('.');
    if (p.back() == ']' && bracket != std::string::npos && (dot == std::string::npos || bracket > dot))
      p.erase(bracket);
    else if (dot != std::string::npos)
      p.erase(dot);
    else
      break;
  }
  return nullptr;
}

void raise_if_failed(const config::ConfigError& e, const ParamTable& table, void* object, const KeyLocations& where,
                     const std::string& default_file) {
  if (e.ok()) return;
  const std::string path = error_path(e);
  const KeyLocation* loc = locate(where, path);
  std::string msg = (loc != nullptr ? loc->file : default_file) + ": " + path + ": must be " + e.allowed;
  const config::ParamRef ref = config::find_param(table, object, path.c_str());
  if (ref && ref.size() == 1) {
    const Param& p = *ref.param;
    if (p.type == ParamType::kChoice || p.type == ParamType::kBoolean)
      msg += "; got " + file_value(p, ref.owner);
    else if (p.type != ParamType::kText && p.type != ParamType::kSection)
      msg += "; got " + format_number(ref.get());
  }
  if (loc != nullptr) msg += line_suffix(loc->line);
  throw ConfigFileError(msg);
}

std::string write_yaml(const ParamTable& table, const void* object) {
  std::vector<Entry> entries;
  applicable(table, object, entries);
  std::string out;
  write_level(entries, 0, out);
  return out;
}

}  // namespace skid::config_file

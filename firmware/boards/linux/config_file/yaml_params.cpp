#include "config_file/yaml_params.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <yaml-cpp/eventhandler.h>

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

/// Names and texts are plain or quoted scalars, or tagged !!str; another tag is an error.
void require_text_tag(const YAML::Node& n, const std::string& file, const std::string& path, const std::string& allowed) {
  const std::string& tag = n.Tag();
  if (tag == "?" || tag == "!" || tag == "tag:yaml.org,2002:str") return;
  fail(file, path, "'" + n.Scalar() + "' is tagged " + tag + "; write it plain or quoted; must be " + allowed, n);
}

/// A value given: the key is there, whatever its value (`key: ~` is given, and an error where it is read).
bool given_value(const YAML::Node& n) { return n.IsDefined(); }

[[noreturn]] void fail_null(const std::string& file, const std::string& path, const std::string& allowed,
                            const YAML::Node& n) {
  fail(file, path, "has no value (null); write " + allowed + ", or leave the key out for its default", n);
}

/// Numbers and booleans are plain scalars: "1.5" in quotes or with a tag other than the core schema's own
/// (!!float, !!int; !!bool) is a text, not a number.
void require_plain(const YAML::Node& n, const std::string& file, const std::string& path, const char* what,
                   std::initializer_list<const char*> core_tags, const std::string& allowed) {
  const std::string& tag = n.Tag();
  if (tag == "?") return;
  for (const char* t : core_tags)
    if (tag == t) return;
  if (tag == "!")
    fail(file, path, "'" + n.Scalar() + "' is quoted, so it is a text, not " + what + "; write it without quotes; must be " + allowed, n);
  fail(file, path, "'" + n.Scalar() + "' is tagged " + tag + ", not " + what + "; write it plain; must be " + allowed, n);
}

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
        if (!kv.first.IsScalar())
          fail(ln.src->file, path, "a key must be a name, not a list or a mapping", kv.first);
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
        if (given_value(n) && in_scope(group, *ln.src)) given.push_back({n, ln.src});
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
    for (const LevelNode& g : given) {
      if (g.node.IsNull()) fail_null(g.src->file, kp, "a mapping of keys to values", g.node);
      if (!g.node.IsMap()) fail(g.src->file, kp, "expected a mapping of keys to values", g.node);
    }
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
    if (n.IsNull()) fail_null(file, path, "a number", n);
    if (!n.IsScalar()) fail(file, path, "expected a number, not a " + std::string(n.IsMap() ? "mapping" : "list") +
                                            "; must be " + allowed, n);
    require_plain(n, file, path, "a number", {"tag:yaml.org,2002:float", "tag:yaml.org,2002:int"}, allowed);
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
    if (n.IsNull()) fail_null(file, kp, allowed, n);
    switch (p.type) {
      case ParamType::kNumber:
      case ParamType::kInteger:
        p.set(owner, 0, number(p, p.range, n, file, kp));
        return;
      case ParamType::kBoolean: {
        bool b = false;
        if (n.IsScalar()) require_plain(n, file, kp, "true or false", {"tag:yaml.org,2002:bool"}, allowed);
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) fail(file, kp, "expected true or false", n);
        p.set(owner, 0, b ? 1.0 : 0.0);
        return;
      }
      case ParamType::kChoice: {
        if (n.IsScalar()) {
          require_text_tag(n, file, kp, allowed);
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
        require_text_tag(n, file, kp, allowed);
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
        for (int c = 0; c < p.columns; ++c) {
          if (c > 0) shape += ", ";
          shape += p.column_info[c].key;
        }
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


std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

/// The streaming pass of parse_yaml(): counts documents and nodes from the parser's events, builds nothing,
/// and knows the key path of each node for its message.
class EventCounter : public YAML::EventHandler {
 public:
  explicit EventCounter(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw ConfigFileError(file_ + ": a second YAML document at line " + std::to_string(mark.line + 1) +
                            "; a configuration file is one document");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    stack_.push_back({false, true, {}, 0});
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    stack_.push_back({true, true, {}, 0});
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Level {
    bool map;
    bool at_key;      ///< a mapping: the next node is a key
    std::string key;  ///< a mapping: the last key read (names the value that follows it)
    std::size_t index;
  };

  /// One node; in a mapping a key and a value alternate (a scalar key names the value's path).
  void node(const YAML::Mark& mark, const std::string* scalar) {
    if (++nodes_ > kMaxYamlNodes)
      throw ConfigFileError(file_ + ": " + (path().empty() ? std::string("document") : path()) +
                            ": more than " + std::to_string(kMaxYamlNodes) +
                            " YAML nodes in the file (a list far longer than any key allows?) (line " +
                            std::to_string(mark.line + 1) + ")");
    if (stack_.empty()) return;
    Level& l = stack_.back();
    if (l.map) {
      if (l.at_key) l.key = scalar != nullptr ? *scalar : "?";
      l.at_key = !l.at_key;
    } else {
      l.index++;
    }
  }

  std::string path() const {
    std::string p;
    for (const Level& l : stack_) {
      if (l.map) {
        if (!l.key.empty()) p += (p.empty() ? "" : ".") + l.key;
      } else if (l.index > 0) {
        p += "[" + std::to_string(l.index - 1) + "]";
      }
    }
    return p;
  }

  std::string file_;
  int documents_ = 0;
  std::size_t nodes_ = 0;
  std::vector<Level> stack_;
};

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  if (text.size() > kMaxConfigFileBytes)
    throw ConfigFileError(file + ": " + std::to_string(text.size()) + " bytes; a configuration file has at most " +
                          std::to_string(kMaxConfigFileBytes) + " bytes");
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    EventCounter counter(file);
    while (parser.HandleNextDocument(counter)) {
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigFileError(file + ": not valid YAML: " + e.what());
  }
}

YAML::Node load_yaml(const std::string& path) {
  // O_NONBLOCK: opening a FIFO without a writer does not wait; fstat() then refuses everything but a regular
  // file before a byte is read (a FIFO, /dev/zero, a terminal, a directory, a socket).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw ConfigFileError(path + ": cannot open the file: " + std::strerror(errno));
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw ConfigFileError(path + ": cannot read the file: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw ConfigFileError(path + ": not a regular file (" + file_kind(st.st_mode) +
                          "); a configuration file must be a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxConfigFileBytes)
    throw ConfigFileError(path + ": " + std::to_string(st.st_size) + " bytes; a configuration file has at most " +
                          std::to_string(kMaxConfigFileBytes) + " bytes");
  // Read at most one byte past the limit: a file that grows while it is read (or a regular file of the /proc
  // kind whose size says 0) is still bounded.
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw ConfigFileError(path + ": cannot read the file: " + std::strerror(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > kMaxConfigFileBytes)
      throw ConfigFileError(path + ": more than " + std::to_string(kMaxConfigFileBytes) +
                            " bytes; a configuration file has at most " + std::to_string(kMaxConfigFileBytes) +
                            " bytes");
  }
  if (!text.empty() && text.back() != '\n') {
    const auto lines = std::count(text.begin(), text.end(), '\n') + 1;
    throw ConfigFileError(path + ": the last line (line " + std::to_string(lines) +
                          ") does not end with a newline: the file may be cut off; end it with a newline");
  }
  return parse_yaml(text, path);
}

KeyLocations read_params(const ParamTable& table, void* object, const std::vector<YamlSource>& sources) {
  KeyLocations where;
  std::vector<LevelNode> nodes;
  for (const YamlSource& s : sources) {
    if (!s.root.IsMap()) fail(s.file, "", "expected a mapping of keys to values", s.root);
    nodes.push_back({s.root, &s});
  }
  try {
    Reader(where).level({{&table, object, 0}}, nodes, "");
  } catch (const YAML::Exception& e) {  // the reader checks shapes first; this is the net under it
    throw ConfigFileError((sources.empty() ? std::string() : sources.front().file + ": ") + e.what());
  }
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

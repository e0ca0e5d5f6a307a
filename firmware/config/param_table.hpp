// Parameter tables: each configuration struct describes its members once, in one constexpr table of Param
// entries (the file key, unit, allowed interval, description, how to read and write the member). From the
// table come
//   - the struct's check(): check_params() enforces every entry's range, list length and matrix shape, and
//     the struct adds its cross-field rules, whose text is the entry's `rule` (rule_violation());
//   - the file loaders (firmware/boards/linux/config_file): which keys a mapping may hold, their types, what
//     is required, and the writer that prints a configuration back as a file;
//   - the reference tables of the docs (skid-sim config-doc), generated and checked by a test;
//   - tools that address a parameter by its dotted file path ("controllers.iol.k11"): find_param().
// Field names equal the file keys. Defaults are the members' initial values (the docs read them from a
// default-constructed struct); `default_text` says so where the loader computes one.
//
// A table is static constant data (no heap, no constructors at run time), usable for every scalar S of the
// core: values travel as double (exact for float and for every integer the tables hold). Builders:
//   number<&T::m>(key, unit, interval, description)        S member
//   integer<&T::m>(key, unit, interval, description)       integral member
//   boolean<&T::m>(key, description)
//   choice<&T::m>(key, names, description)                 enum member, names[i] for the value i
//   text<&T::m>(key, description, identifier)              char array (or a host std::string)
//   list<&T::m>(key, unit, interval, description, min, max) std::array / Eigen vector / host std::vector
//   records<&T::m, &T::count, &E::c0, &E::c1, ...>(key, description, columns, min, max)
//                                                           a list of [c0, c1, ...] entries (spline waypoints)
//   matrix<&T::m>(key, unit, interval, description, diagonal)  N x N Eigen matrix
//   section<&T::m>(key, description)                       nested struct with its own params() and check()
//   inline_section<&T::m>()                                its keys appear in this mapping (variants)
// and the modifiers .with_rule(text), .with_default_text(text), .as_required(), .only_with(key, values...)
// (the entry applies only while the sibling choice `key` has one of the values), .given_by<&T::flag>() (an
// optional list whose presence is a member flag), .with_scope(n) (the robot part of a scenario).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "config/config_error.hpp"
#include "config/interval.hpp"

namespace skid::config {

enum class ParamType : std::uint8_t {
  kNumber,   ///< one real value
  kInteger,  ///< one whole number
  kBoolean,  ///< true or false
  kChoice,   ///< one of a list of names (an enum)
  kText,     ///< a name
  kList,     ///< a list of numbers, or of records of `columns` numbers
  kMatrix,   ///< an N x N matrix: a list of N diagonal entries or a list of N rows
  kSection,  ///< a nested mapping with its own table
};

struct ParamTable;

/// One column of a record list ([t_s, x_m, y_m]).
struct ParamColumn {
  const char* key;
  const char* unit;
  Interval range;
};

inline constexpr std::size_t kAllowedTextCapacity = 112;

struct Param {
  // ---- what the file and the docs show
  const char* key = "";
  ParamType type = ParamType::kNumber;
  const char* unit = "";                 ///< SI unit of every number ("m", "1/s"), "" when none
  const char* description = "";
  Interval range{};                      ///< every number of the entry (record lists: per column instead)
  char allowed[kAllowedTextCapacity] = {};  ///< generated: what check() reports, e.g. "a list of 1 to 8 numbers"
  const char* rule = nullptr;            ///< a cross-field rule of the struct on this key: its error text and docs
  const char* default_text = nullptr;    ///< docs: the default where it is not the member's initial value
  bool required = false;                 ///< a file must give the key
  std::uint8_t scope = 0;                ///< nonzero: this section starts that scope (see the loaders); 0 inherits

  // ---- applicability: only while the sibling choice `when_key` has a value whose bit is set in when_mask
  const char* when_key = nullptr;
  std::uint32_t when_mask = 0;

  // ---- values as double: element i (numbers, integers, booleans 0/1, choices by index, list and matrix entries)
  double (*get)(const void* owner, int i) = nullptr;
  void (*set)(void* owner, int i, double v) = nullptr;
  bool integral = false;                 ///< whole numbers (integers, integer lists)

  // ---- lists and matrices
  std::uint8_t columns = 1;              ///< numbers per list entry; a matrix: its dimension N
  int min_count = 1;                     ///< list entries at least
  int max_count = 1;                     ///< list entries at most
  int (*count)(const void* owner) = nullptr;       ///< list entries in use; null: list_count() trims zeros
  bool (*resize)(void* owner, int n) = nullptr;    ///< sets the entries in use (new ones zero); false: too many
  const ParamColumn* column_info = nullptr;        ///< record lists: key, unit, range of each column
  bool diagonal = false;                 ///< matrix: off-diagonal entries must be zero (written as the diagonal)
  bool (*given)(const void* owner) = nullptr;      ///< optional list: whether it was given
  void (*set_given)(void* owner, bool g) = nullptr;

  // ---- choices
  const char* const* choices = nullptr;
  std::uint8_t choice_count = 0;

  // ---- text
  const char* (*get_text)(const void* owner) = nullptr;
  bool (*set_text)(void* owner, const char* s, std::size_t n) = nullptr;  ///< false: too long
  std::size_t text_capacity = 0;         ///< longest text + 1 (fixed arrays); 0: unbounded (host strings)
  bool identifier = false;               ///< letters, digits, '-' and '_' only, not empty

  // ---- sections
  const ParamTable* table = nullptr;
  void* (*sub)(void* owner) = nullptr;
  ConfigError (*check)(const void* sub) = nullptr;  ///< the section's own check(): ranges and rules
  bool inlined = false;                  ///< the section's keys appear in the enclosing mapping

  // ---- modifiers
  consteval Param with_rule(const char* text) const {
    Param p = *this;
    p.rule = text;
    return p;
  }
  consteval Param with_default_text(const char* text) const {
    Param p = *this;
    p.default_text = text;
    return p;
  }
  consteval Param as_required() const {
    Param p = *this;
    p.required = true;
    return p;
  }
  consteval Param with_scope(std::uint8_t s) const {
    Param p = *this;
    p.scope = s;
    return p;
  }
  template <class E, class... More>
  consteval Param only_with(const char* sibling_key, E value, More... more) const {
    Param p = *this;
    p.when_key = sibling_key;
    p.when_mask = (std::uint32_t{1} << static_cast<unsigned>(value));
    ((p.when_mask |= std::uint32_t{1} << static_cast<unsigned>(more)), ...);
    return p;
  }
  template <auto Flag>
  consteval Param given_by() const;
};

/// The entries of one struct, in file order.
struct ParamTable {
  const Param* entries = nullptr;
  std::size_t count = 0;

  template <std::size_t N>
  constexpr explicit ParamTable(const Param (&e)[N]) : entries(e), count(N) {}
  constexpr const Param* begin() const { return entries; }
  constexpr const Param* end() const { return entries + count; }
  /// The entry named key[0, length) of this table itself (inline sections are not searched); null if none.
  const Param* entry(const char* key, std::size_t length) const;
  const Param* entry(const char* key) const { return entry(key, std::strlen(key)); }
};

// ---- generic operations --------------------------------------------------------------------------------

/// Whether entry p of table applies to owner (its only_with condition holds).
bool applies(const ParamTable& table, const Param& p, const void* owner);

/// Checks every applicable entry of table on object: numbers finite and within range, integers whole, list
/// lengths, matrix shapes, names, choices; every section through its own check(), the error prefixed with the
/// section's key. The error names the key relative to table.
ConfigError check_params(const ParamTable& table, const void* object);

/// The error of a cross-field rule: the entry `key` of table with its rule text as the allowed range.
ConfigError rule_violation(const ParamTable& table, const char* key, int index = -1, int index2 = -1);

/// Entries in use of a list: count(), or for a fixed array its capacity less trailing zeros, at least min_count.
int list_count(const Param& p, const void* owner);

/// Number of values of an entry: 1 (scalars), entries x columns (lists), N x N (matrices), 0 (text, sections).
int value_count(const Param& p, const void* owner);

/// A parameter found by its dotted file path, e.g. "controllers.iol.k11", "trajectory.center_m[1]",
/// "controllers.dfl.Kp[1]" (diagonal entry) or "controllers.iol.Kp[0][1]", "trajectory.waypoints[2][0]".
/// Inline sections are resolved by their condition (trajectory.radius_m is the circle's while the type is
/// circle). An index must name an entry in use, or, in a fixed-size list, one within its capacity
/// ("trajectory.y_coeffs[5]" while the file gives four). A host tool reads and sets values through it and then
/// runs the struct's check().
struct ParamRef {
  const Param* param = nullptr;  ///< null: no such key
  void* owner = nullptr;         ///< the struct that holds the member
  int index = -1;                ///< the element named by the [i] / [i][j] suffix, -1: the whole entry

  explicit operator bool() const { return param != nullptr; }
  /// Values this reference spans: 1 with an index, else value_count().
  int size() const;
  /// Value i of the referenced values (0 for a scalar or an indexed element).
  double get(int i = 0) const;
  void set(double v) const { set(0, v); }
  void set(int i, double v) const;
};

ParamRef find_param(const ParamTable& table, void* object, const char* path);

template <class T>
ConfigError check_params(const T& object) {
  return check_params(T::params(), &object);
}

template <class T>
ParamRef find_param(T& object, const char* path) {
  return find_param(T::params(), &object, path);
}

// ---- builders ------------------------------------------------------------------------------------------

namespace detail {

template <class M>
struct member_pointer;
template <class C, class V>
struct member_pointer<V C::*> {
  using owner = C;
  using value = V;
};
template <auto M>
using owner_of = typename member_pointer<decltype(M)>::owner;
template <auto M>
using value_of = typename member_pointer<decltype(M)>::value;

template <auto M>
constexpr const value_of<M>& member(const void* o) {
  return static_cast<const owner_of<M>*>(o)->*M;
}
template <auto M>
constexpr value_of<M>& member(void* o) {
  return static_cast<owner_of<M>*>(o)->*M;
}

/// Not constexpr: reaching it while building a table makes the table a compile error.
void param_table_is_malformed();

template <class V>
struct is_std_array : std::false_type {};
template <class E, std::size_t N>
struct is_std_array<std::array<E, N>> : std::true_type {};

/// Capacity of a fixed-size container (std::array, Eigen vector); 0 for a resizable one.
template <class V>
constexpr int fixed_size() {
  if constexpr (is_std_array<V>::value) {
    return static_cast<int>(std::tuple_size_v<V>);
  } else if constexpr (requires { V::RowsAtCompileTime; }) {
    return static_cast<int>(V::RowsAtCompileTime);
  } else {
    return 0;
  }
}

template <std::size_t N>
consteval void append(char (&out)[N], const char* s) {
  std::size_t n = 0;
  while (out[n] != '\0') ++n;
  while (*s != '\0' && n + 1 < N) out[n++] = *s++;
  out[n] = '\0';
}

template <std::size_t N>
consteval void append(char (&out)[N], long v) {
  char digits[24] = {};
  int d = 0;
  const bool negative = v < 0;
  unsigned long u = negative ? static_cast<unsigned long>(-v) : static_cast<unsigned long>(v);
  do {
    digits[d++] = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  char text[26] = {};
  int n = 0;
  if (negative) text[n++] = '-';
  while (d > 0) text[n++] = digits[--d];
  append(out, text);
}

consteval Param base(const char* key, ParamType type, const char* unit, const char* range, const char* description) {
  Param p;
  p.key = key;
  p.type = type;
  p.unit = unit;
  p.description = description;
  p.range = interval(range);
  return p;
}

/// "a list of 1 to 8 numbers", "a list of 2 integers", with ", each > 0" for a bounded range.
consteval void list_allowed(Param& p, const char* noun) {
  append(p.allowed, "a list of ");
  append(p.allowed, static_cast<long>(p.min_count));
  if (p.max_count != p.min_count) {
    append(p.allowed, " to ");
    append(p.allowed, static_cast<long>(p.max_count));
  }
  append(p.allowed, " ");
  append(p.allowed, noun);
  if (p.range.bounded()) {
    append(p.allowed, p.range.has_lo && p.range.has_hi ? ", each in " : ", each ");
    append(p.allowed, p.range.text);
  }
}

}  // namespace detail

template <auto M>
consteval Param number(const char* key, const char* unit, const char* range, const char* description) {
  Param p = detail::base(key, ParamType::kNumber, unit, range, description);
  detail::append(p.allowed, p.range.bounded() ? range : "a finite number");
  p.get = [](const void* o, int) { return static_cast<double>(detail::member<M>(o)); };
  p.set = [](void* o, int, double v) { detail::member<M>(o) = static_cast<detail::value_of<M>>(v); };
  return p;
}

template <auto M>
consteval Param integer(const char* key, const char* unit, const char* range, const char* description) {
  using V = detail::value_of<M>;
  static_assert(std::is_integral_v<V>);
  Param p = detail::base(key, ParamType::kInteger, unit, range, description);
  // Integers are stored in their member only within a closed range the type can hold (the readers check it).
  if (!(p.range.has_lo && p.range.has_hi && p.range.lo >= static_cast<double>(std::numeric_limits<V>::min()) &&
        p.range.hi <= static_cast<double>(std::numeric_limits<V>::max())))
    detail::param_table_is_malformed();
  p.integral = true;
  detail::append(p.allowed, "an integer");
  if (p.range.bounded()) {
    detail::append(p.allowed, p.range.has_lo && p.range.has_hi ? " in " : " ");
    detail::append(p.allowed, range);
  }
  p.get = [](const void* o, int) { return static_cast<double>(detail::member<M>(o)); };
  // A value the member's type cannot hold (only a direct set() can pass one: the readers check the range first)
  // is stored as the type's nearest limit, NaN as 0: never a conversion with undefined behaviour.
  p.set = [](void* o, int, double v) {
    constexpr double lo = static_cast<double>(std::numeric_limits<V>::min());
    constexpr double hi = static_cast<double>(std::numeric_limits<V>::max());
    detail::member<M>(o) = !(v == v) ? V{0} : v <= lo ? std::numeric_limits<V>::min()
                                          : v >= hi ? std::numeric_limits<V>::max() : static_cast<V>(v);
  };
  return p;
}

template <auto M>
consteval Param boolean(const char* key, const char* description) {
  Param p = detail::base(key, ParamType::kBoolean, "", "", description);
  detail::append(p.allowed, "true or false");
  p.get = [](const void* o, int) { return detail::member<M>(o) ? 1.0 : 0.0; };
  p.set = [](void* o, int, double v) { detail::member<M>(o) = v != 0.0; };
  return p;
}

template <auto M, std::size_t N>
consteval Param choice(const char* key, const char* const (&names)[N], const char* description) {
  using E = detail::value_of<M>;
  static_assert(std::is_enum_v<E> && N >= 1 && N <= 32);
  Param p = detail::base(key, ParamType::kChoice, "", "", description);
  p.choices = names;
  p.choice_count = static_cast<std::uint8_t>(N);
  detail::append(p.allowed, "one of: ");
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) detail::append(p.allowed, ", ");
    detail::append(p.allowed, names[i]);
  }
  p.get = [](const void* o, int) { return static_cast<double>(static_cast<int>(detail::member<M>(o))); };
  p.set = [](void* o, int, double v) { detail::member<M>(o) = static_cast<E>(static_cast<int>(v)); };
  return p;
}

template <auto M>
consteval Param text(const char* key, const char* description, bool identifier) {
  using V = detail::value_of<M>;
  Param p = detail::base(key, ParamType::kText, "", "", description);
  p.identifier = identifier;
  if constexpr (std::is_array_v<V>) {
    p.text_capacity = std::extent_v<V>;
    detail::append(p.allowed, identifier ? "a name of letters, digits, '-' and '_', " : "a text of ");
    detail::append(p.allowed, static_cast<long>(std::extent_v<V>) - 1);
    detail::append(p.allowed, " characters at most");
    p.get_text = [](const void* o) -> const char* { return detail::member<M>(o); };
    p.set_text = [](void* o, const char* s, std::size_t n) {
      if (n + 1 > std::extent_v<V>) return false;
      char* dst = detail::member<M>(o);
      std::memcpy(dst, s, n);
      dst[n] = '\0';
      return true;
    };
  } else {  // a host string
    detail::append(p.allowed, identifier ? "a name of letters, digits, '-' and '_'" : "a text");
    p.get_text = [](const void* o) -> const char* { return detail::member<M>(o).c_str(); };
    p.set_text = [](void* o, const char* s, std::size_t n) {
      detail::member<M>(o).assign(s, n);
      return true;
    };
  }
  return p;
}

template <auto M>
consteval Param list(const char* key, const char* unit, const char* range, const char* description, int min_count,
                     int max_count) {
  using V = detail::value_of<M>;
  constexpr int capacity = detail::fixed_size<V>();
  Param p = detail::base(key, ParamType::kList, unit, range, description);
  p.min_count = min_count;
  p.max_count = max_count;
  if (capacity > 0 && (max_count != capacity || min_count < 1)) detail::param_table_is_malformed();
  p.get = [](const void* o, int i) { return static_cast<double>(detail::member<M>(o)[i]); };
  if constexpr (capacity > 0) {
    using E = std::remove_cvref_t<decltype(std::declval<V&>()[0])>;
    p.integral = std::is_integral_v<E>;
    p.set = [](void* o, int i, double v) { detail::member<M>(o)[i] = static_cast<E>(v); };
    // count stays null: the entries in use are the capacity less trailing zeros, at least min_count
    // (list_count()), so that x_coeffs: [0, 3] reads and writes back as two entries.
    p.resize = [](void* o, int n) {
      if (n < 0 || n > capacity) return false;
      for (int i = n; i < capacity; ++i) detail::member<M>(o)[i] = E(0);
      return true;
    };
  } else {  // a host vector
    using E = typename V::value_type;
    p.integral = std::is_integral_v<E>;
    p.set = [](void* o, int i, double v) { detail::member<M>(o)[static_cast<std::size_t>(i)] = static_cast<E>(v); };
    p.count = [](const void* o) { return static_cast<int>(detail::member<M>(o).size()); };
    p.resize = [](void* o, int n) {
      detail::member<M>(o).assign(static_cast<std::size_t>(n), E(0));
      return true;
    };
  }
  detail::list_allowed(p, p.integral ? (max_count == 1 ? "integer" : "integers") : (max_count == 1 ? "number" : "numbers"));
  return p;
}

template <auto M, auto Count, auto... Columns, std::size_t K>
consteval Param records(const char* key, const char* description, const ParamColumn (&columns)[K], int min_count,
                        int max_count) {
  static_assert(sizeof...(Columns) == K && K >= 1 && K <= 8);
  using V = detail::value_of<M>;
  constexpr int capacity = detail::fixed_size<V>();
  static_assert(capacity > 0);
  Param p = detail::base(key, ParamType::kList, "", "", description);
  p.columns = static_cast<std::uint8_t>(K);
  p.column_info = columns;
  p.min_count = min_count;
  p.max_count = max_count;
  if (max_count > capacity || min_count < 0) detail::param_table_is_malformed();
  p.get = [](const void* o, int i) {
    constexpr std::common_type_t<decltype(Columns)...> kColumns[] = {Columns...};
    return static_cast<double>(detail::member<M>(o)[static_cast<std::size_t>(i) / K].*kColumns[static_cast<std::size_t>(i) % K]);
  };
  p.set = [](void* o, int i, double v) {
    constexpr std::common_type_t<decltype(Columns)...> kColumns[] = {Columns...};
    auto& field = detail::member<M>(o)[static_cast<std::size_t>(i) / K].*kColumns[static_cast<std::size_t>(i) % K];
    field = static_cast<std::remove_cvref_t<decltype(field)>>(v);
  };
  p.count = [](const void* o) { return static_cast<int>(detail::member<Count>(o)); };
  p.resize = [](void* o, int n) {
    if (n < 0 || n > capacity) return false;
    detail::member<Count>(o) = static_cast<detail::value_of<Count>>(n);
    for (int i = n; i < capacity; ++i) detail::member<M>(o)[static_cast<std::size_t>(i)] = {};
    return true;
  };
  detail::append(p.allowed, "a list of ");
  detail::append(p.allowed, static_cast<long>(min_count));
  detail::append(p.allowed, " to ");
  detail::append(p.allowed, static_cast<long>(max_count));
  detail::append(p.allowed, " entries [");
  for (std::size_t c = 0; c < K; ++c) {
    if (c > 0) detail::append(p.allowed, ", ");
    detail::append(p.allowed, columns[c].key);
  }
  detail::append(p.allowed, "]");
  for (std::size_t c = 0; c < K; ++c) {
    if (!columns[c].range.bounded()) continue;
    detail::append(p.allowed, ", ");
    detail::append(p.allowed, columns[c].key);
    detail::append(p.allowed, " ");
    detail::append(p.allowed, columns[c].range.text);
  }
  return p;
}

template <auto M>
consteval Param matrix(const char* key, const char* unit, const char* range, const char* description, bool diagonal) {
  using V = detail::value_of<M>;
  constexpr int n = static_cast<int>(V::RowsAtCompileTime);
  static_assert(n == static_cast<int>(V::ColsAtCompileTime) && n >= 1 && n <= 8);
  Param p = detail::base(key, ParamType::kMatrix, unit, range, description);
  p.columns = static_cast<std::uint8_t>(n);
  p.min_count = p.max_count = n;
  p.diagonal = diagonal;
  p.get = [](const void* o, int i) { return static_cast<double>(detail::member<M>(o)(i / n, i % n)); };
  p.set = [](void* o, int i, double v) {
    detail::member<M>(o)(i / n, i % n) = static_cast<typename V::Scalar>(v);
  };
  detail::append(p.allowed, diagonal ? "a diagonal " : "a ");
  detail::append(p.allowed, static_cast<long>(n));
  detail::append(p.allowed, "x");
  detail::append(p.allowed, static_cast<long>(n));
  detail::append(p.allowed, " matrix");
  if (p.range.bounded()) {
    detail::append(p.allowed, diagonal ? " with entries " : " with diagonal entries ");
    detail::append(p.allowed, range);
  } else {
    detail::append(p.allowed, " of finite numbers");
  }
  return p;
}

/// Element I of an owner that is itself a vector (an Eigen vector as a section: initial_state).
template <class Owner, int I>
consteval Param element(const char* key, const char* unit, const char* range, const char* description) {
  Param p = detail::base(key, ParamType::kNumber, unit, range, description);
  detail::append(p.allowed, p.range.bounded() ? range : "a finite number");
  p.get = [](const void* o, int) { return static_cast<double>((*static_cast<const Owner*>(o))[I]); };
  p.set = [](void* o, int, double v) {
    auto& e = (*static_cast<Owner*>(o))[I];
    e = static_cast<std::remove_cvref_t<decltype(e)>>(v);
  };
  return p;
}

template <auto M>
consteval Param section(const char* key, const char* description) {
  using V = detail::value_of<M>;
  Param p = detail::base(key, ParamType::kSection, "", "", description);
  detail::append(p.allowed, "a mapping");
  p.table = &V::params();
  p.sub = [](void* o) -> void* { return &detail::member<M>(o); };
  p.check = [](const void* s) { return static_cast<const V*>(s)->check(); };
  return p;
}

/// A section whose type has no params()/check() of its own (a host vector): its table and check_params().
template <auto M>
consteval Param section(const char* key, const char* description, const ParamTable& table) {
  Param p = detail::base(key, ParamType::kSection, "", "", description);
  detail::append(p.allowed, "a mapping");
  p.table = &table;
  p.sub = [](void* o) -> void* { return &detail::member<M>(o); };
  return p;
}

template <auto M>
consteval Param inline_section() {
  Param p = section<M>("", "");
  p.inlined = true;
  return p;
}

template <auto Flag>
consteval Param Param::given_by() const {
  Param p = *this;
  p.given = [](const void* o) { return static_cast<bool>(detail::member<Flag>(o)); };
  p.set_given = [](void* o, bool g) { detail::member<Flag>(o) = g; };
  return p;
}

}  // namespace skid::config

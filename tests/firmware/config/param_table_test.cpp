// The parameter-table machinery on a hand-made struct holding one entry of every kind: the compile-time
// interval parser, the generated allowed texts, check_params() (ranges, lengths, shapes, names, conditions,
// sections), rule_violation(), find_param() by dotted path, and ConfigError's path.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "config/param_table.hpp"
#include "model/vehicle_params.hpp"
#include "support/config_path.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using skid::config::ConfigError;
using skid::config::interval;
using skid::config::Param;
using skid::config::ParamTable;
using skid::test::path_of;

// ---- the interval parser, at compile time -----------------------------------------------------------------
static_assert(!interval("").bounded());
static_assert(interval("> 0").has_lo && interval("> 0").lo_open && interval("> 0").lo == 0.0 && !interval("> 0").has_hi);
static_assert(interval(">= -1.5").lo == -1.5 && !interval(">= -1.5").lo_open);
static_assert(interval("< 2").has_hi && interval("< 2").hi_open && !interval("< 2").has_lo);
static_assert(interval("<= 2").hi == 2.0 && !interval("<= 2").hi_open);
static_assert(interval("[1e-6, 1e-2]").lo == 1e-6 && interval("[1e-6, 1e-2]").hi == 1e-2);
static_assert(interval("[1.0e-4, 0.005]").lo == 1.0e-4 && interval("[1.0e-4, 0.005]").hi == 0.005);
static_assert(interval("(0, 3600]").lo_open && !interval("(0, 3600]").hi_open && interval("(0, 3600]").hi == 3600.0);
static_assert(interval("[-3, 3)").lo == -3.0 && interval("[-3, 3)").hi_open);
static_assert(interval("[1, 1e5]").hi == 100000.0);

enum class Shape : std::uint8_t { kRound = 0, kSquare = 1 };
inline constexpr const char* kShapeNames[] = {"round", "square"};

struct Inner {
  double x = 1.0;
  static constexpr const ParamTable& params();
  ConfigError check() const;
};
inline constexpr Param kInnerParams[] = {
    skid::config::number<&Inner::x>("x", "m", "", "x").with_rule("not 3"),
};
inline constexpr ParamTable kInnerTable{kInnerParams};
constexpr const ParamTable& Inner::params() { return kInnerTable; }
ConfigError Inner::check() const {
  if (const ConfigError e = skid::config::check_params(*this); !e.ok()) return e;
  if (x == 3.0) return skid::config::rule_violation(params(), "x");
  return {};
}

struct Record {
  double t_s = 0.0;
  double v_mps = 0.0;
};
inline constexpr skid::config::ParamColumn kRecordColumns[] = {
    {"t_s", "s", interval(">= 0")},
    {"v_mps", "m/s", interval("")},
};

struct Sample {
  Shape shape = Shape::kRound;
  double radius_m = 2.0;
  double side_m = 1.0;
  int count = 3;
  bool enabled = true;
  char name[8] = "abc";
  std::array<double, 4> coeffs{1.0, 2.0, 0.0, 0.0};
  Eigen::Matrix2d K = Eigen::Matrix2d::Identity();
  Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
  std::array<Record, 4> records{};
  int record_count = 1;
  Inner inner;

  static constexpr const ParamTable& params();
  ConfigError check() const { return skid::config::check_params(*this); }
};

inline constexpr Param kSampleParams[] = {
    skid::config::choice<&Sample::shape>("shape", kShapeNames, "shape"),
    skid::config::number<&Sample::radius_m>("radius_m", "m", "> 0", "radius").only_with("shape", Shape::kRound),
    skid::config::number<&Sample::side_m>("side_m", "m", "(0, 10]", "side").only_with("shape", Shape::kSquare),
    skid::config::integer<&Sample::count>("count", "", "[1, 5]", "count"),
    skid::config::boolean<&Sample::enabled>("enabled", "on"),
    skid::config::text<&Sample::name>("name", "name", true),
    skid::config::list<&Sample::coeffs>("coeffs", "", ">= 0", "coefficients", 1, 4),
    skid::config::matrix<&Sample::K>("K", "1/s", "> 0", "diagonal gain", true),
    skid::config::matrix<&Sample::P>("P", "", "", "full matrix", false),
    skid::config::records<&Sample::records, &Sample::record_count, &Record::t_s, &Record::v_mps>(
        "records", "records", kRecordColumns, 0, 4),
    skid::config::section<&Sample::inner>("inner", "a section"),
};
inline constexpr ParamTable kSampleTable{kSampleParams};
constexpr const ParamTable& Sample::params() { return kSampleTable; }

const char* allowed_of(const char* key) { return kSampleTable.entry(key)->allowed; }

}  // namespace

TEST_GROUP(ParamTable){};

TEST(ParamTable, IntervalsContainFiniteValuesWithinTheirBounds) {
  constexpr auto open_closed = interval("(0, 3600]");
  CHECK_FALSE(open_closed.contains(0.0));
  CHECK_TRUE(open_closed.contains(std::nextafter(0.0, 1.0)));
  CHECK_TRUE(open_closed.contains(3600.0));
  CHECK_FALSE(open_closed.contains(std::nextafter(3600.0, 4000.0)));
  constexpr auto any = interval("");
  CHECK_TRUE(any.contains(-1e300));
  CHECK_FALSE(any.contains(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(any.contains(std::numeric_limits<double>::infinity()));
  CHECK_FALSE(any.contains(-std::numeric_limits<double>::infinity()));
  CHECK_FALSE(interval(">= 0").contains(-1e-300));
  CHECK_TRUE(interval(">= 0").contains(0.0));
}

TEST(ParamTable, AllowedTextsAreGeneratedFromTheEntries) {
  STRCMP_EQUAL("one of: round, square", allowed_of("shape"));
  STRCMP_EQUAL("> 0", allowed_of("radius_m"));
  STRCMP_EQUAL("(0, 10]", allowed_of("side_m"));
  STRCMP_EQUAL("an integer in [1, 5]", allowed_of("count"));
  STRCMP_EQUAL("true or false", allowed_of("enabled"));
  STRCMP_EQUAL("a name of letters, digits, '-' and '_', 7 characters at most", allowed_of("name"));
  STRCMP_EQUAL("a list of 1 to 4 numbers, each >= 0", allowed_of("coeffs"));
  STRCMP_EQUAL("a diagonal 2x2 matrix with entries > 0", allowed_of("K"));
  STRCMP_EQUAL("a 3x3 matrix of finite numbers", allowed_of("P"));
  STRCMP_EQUAL("a list of 0 to 4 entries [t_s, v_mps], t_s >= 0", allowed_of("records"));
  STRCMP_EQUAL("a mapping", allowed_of("inner"));
  STRCMP_EQUAL("a finite number", kInnerTable.entry("x")->allowed);
}

TEST(ParamTable, CheckNamesTheKeyTheIndexAndTheRange) {
  CHECK_TRUE(Sample{}.check().ok());
  auto expect = [](const Sample& s, const char* path, const char* allowed) {
    const ConfigError e = s.check();
    CHECK_FALSE(e.ok());
    STRCMP_EQUAL(path, path_of(e).c_str());
    STRCMP_EQUAL(allowed, e.allowed);
  };
  Sample s;
  s.radius_m = 0.0;
  expect(s, "radius_m", "> 0");
  s = {};
  s.count = 6;
  expect(s, "count", "an integer in [1, 5]");
  s = {};
  s.name[0] = '\0';
  expect(s, "name", allowed_of("name"));
  s = {};
  s.name[1] = ' ';
  expect(s, "name", allowed_of("name"));
  s = {};
  s.coeffs[1] = -1.0;
  expect(s, "coeffs[1]", allowed_of("coeffs"));
  s = {};
  s.coeffs = {0.0, 0.0, 0.0, std::nan("")};
  expect(s, "coeffs[3]", allowed_of("coeffs"));
  s = {};
  s.K(1, 1) = 0.0;
  expect(s, "K[1]", allowed_of("K"));  // a diagonal matrix is written as its diagonal
  s = {};
  s.K(0, 1) = 0.5;
  expect(s, "K[0][1]", allowed_of("K"));
  s = {};
  s.P(2, 0) = std::numeric_limits<double>::infinity();
  expect(s, "P[2][0]", allowed_of("P"));
  s = {};
  s.P(2, 0) = 7.0;  // any finite entry
  CHECK_TRUE(s.check().ok());
  s = {};
  s.records[0].t_s = -1.0;
  expect(s, "records[0].t_s", allowed_of("records"));
  s = {};
  s.record_count = 5;
  expect(s, "records", allowed_of("records"));
  s = {};
  s.shape = static_cast<Shape>(2);
  expect(s, "shape", "one of: round, square");
  s = {};
  s.inner.x = std::nan("");
  expect(s, "inner.x", "a finite number");
  s = {};
  s.inner.x = 3.0;  // the section's own rule, through its check()
  expect(s, "inner.x", "not 3");
}

TEST(ParamTable, EntriesOfAnotherChoiceAreNotChecked) {
  Sample s;
  s.side_m = -1.0;  // only with shape: square
  CHECK_TRUE(s.check().ok());
  s.shape = Shape::kSquare;
  STRCMP_EQUAL("side_m", s.check().field);
  s.side_m = 10.0;
  s.radius_m = -1.0;  // only with shape: round
  CHECK_TRUE(s.check().ok());
  CHECK_TRUE(skid::config::applies(kSampleTable, *kSampleTable.entry("side_m"), &s));
  CHECK_FALSE(skid::config::applies(kSampleTable, *kSampleTable.entry("radius_m"), &s));
}

TEST(ParamTable, ListsCountTheirEntriesInUse) {
  Sample s;
  const Param& coeffs = *kSampleTable.entry("coeffs");
  LONGS_EQUAL(2, skid::config::list_count(coeffs, &s));  // trailing zeros are not written
  s.coeffs = {0.0, 0.0, 0.0, 0.0};
  LONGS_EQUAL(1, skid::config::list_count(coeffs, &s));  // at least min_count
  CHECK_TRUE(coeffs.resize(&s, 1));
  CHECK_FALSE(coeffs.resize(&s, 5));
  s.record_count = 3;
  LONGS_EQUAL(6, skid::config::value_count(*kSampleTable.entry("records"), &s));
  LONGS_EQUAL(9, skid::config::value_count(*kSampleTable.entry("P"), &s));
  LONGS_EQUAL(1, skid::config::value_count(*kSampleTable.entry("count"), &s));
}

TEST(ParamTable, FindsParametersByTheirDottedPath) {
  Sample s;
  s.record_count = 2;
  s.records[1] = {4.0, -2.5};
  auto ref = skid::config::find_param(s, "radius_m");
  CHECK_TRUE(static_cast<bool>(ref));
  DOUBLES_EQUAL(2.0, ref.get(), 0.0);
  ref.set(7.5);
  DOUBLES_EQUAL(7.5, s.radius_m, 0.0);
  skid::config::find_param(s, "coeffs[3]").set(9.0);  // beyond the two in use, within the capacity
  DOUBLES_EQUAL(9.0, s.coeffs[3], 0.0);
  CHECK_FALSE(skid::config::find_param(s, "coeffs[4]"));
  skid::config::find_param(s, "K[1]").set(4.0);  // the diagonal entry (1, 1)
  DOUBLES_EQUAL(4.0, s.K(1, 1), 0.0);
  skid::config::find_param(s, "P[0][2]").set(-1.0);
  DOUBLES_EQUAL(-1.0, s.P(0, 2), 0.0);
  DOUBLES_EQUAL(-2.5, skid::config::find_param(s, "records[1].v_mps").get(), 0.0);
  DOUBLES_EQUAL(4.0, skid::config::find_param(s, "records[1][0]").get(), 0.0);
  skid::config::find_param(s, "inner.x").set(0.25);
  DOUBLES_EQUAL(0.25, s.inner.x, 0.0);
  LONGS_EQUAL(4, skid::config::find_param(s, "K").size());
  CHECK_TRUE(skid::config::find_param(s, "inner").param->type == skid::config::ParamType::kSection);
  // Not there: unknown key, index beyond the entries in use, an index on a scalar, a malformed suffix.
  CHECK_FALSE(skid::config::find_param(s, "diameter_m"));
  CHECK_FALSE(skid::config::find_param(s, "records[2].t_s"));
  CHECK_FALSE(skid::config::find_param(s, "K[2]"));
  CHECK_FALSE(skid::config::find_param(s, "count[0]"));
  CHECK_FALSE(skid::config::find_param(s, "coeffs[x]"));
  CHECK_FALSE(skid::config::find_param(s, "inner.y"));
  CHECK_FALSE(skid::config::find_param(s, "radius_m.x"));
}

TEST(ParamTable, ErrorPathsJoinSectionsIndexAndMember) {
  ConfigError e{"waypoints", "x"};
  e.index = 12;
  e.member = "t_s";
  STRCMP_EQUAL("robot.trajectory.waypoints[12].t_s",
               path_of(e.in_section("trajectory").in_section("robot")).c_str());
  ConfigError m{"Kp", "x"};
  m.index = 0;
  m.index2 = 1;
  STRCMP_EQUAL("controllers.iol.Kp[0][1]", path_of(m.in_section("iol").in_section("controllers")).c_str());
  char small[6];
  const ConfigError long_key{"abcdefghi", "x"};
  LONGS_EQUAL(9, long_key.write_path(small, sizeof small));
  STRCMP_EQUAL("abcde", small);  // truncated, still terminated
  CHECK_TRUE(ConfigError{}.in_section("x").ok());
}

TEST(ParamTable, TheCoreStructsCheckTheirTablesInFloatToo) {
  skid::model::VehicleParams<float> v;
  CHECK_TRUE(v.check().ok());
  v.mass_kg = 0.0f;
  STRCMP_EQUAL("mass_kg", v.check().field);
  STRCMP_EQUAL("[0.1, 1e5]", v.check().allowed);
  v = {};
  v.d0_m = v.a_m;  // the cross-field rule 0 < d0 < a
  STRCMP_EQUAL("d0_m", v.check().field);
  STRCMP_EQUAL("< a_m (0 < d0_m < a_m, section 2.2)", v.check().allowed);
  skid::model::FrictionCoefficients<float> f;
  f.beta = 0.0f;
  STRCMP_EQUAL("beta", f.check().field);
}

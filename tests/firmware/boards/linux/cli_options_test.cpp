// Command-line numbers: parsed whole, range-checked, the message names the option and the range.
#include <string>

#include "cli/cli_options.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

std::string number_error(const char* text) {
  try {
    cli::number_option("--watchdog-s", text, config::interval("(0, 86400]"));
  } catch (const cli::OptionError& e) {
    return e.what();
  }
  return "";
}

std::string integer_error(const char* text) {
  try {
    cli::integer_option("--cpu", text, 0, 1023);
  } catch (const cli::OptionError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_GROUP(CliOptions){};

TEST(CliOptions, NumbersAreParsedWhole) {
  DOUBLES_EQUAL(5.0, cli::number_option("--watchdog-s", "5", config::interval("(0, 86400]")), 0);
  DOUBLES_EQUAL(0.25, cli::number_option("--watchdog-s", "2.5e-1", config::interval("(0, 86400]")), 0);
  STRCMP_EQUAL("--watchdog-s must be a number in (0, 86400] (got 'abc')", number_error("abc").c_str());
  STRCMP_EQUAL("--watchdog-s must be a number in (0, 86400] (got '5abc')", number_error("5abc").c_str());
  STRCMP_EQUAL("--watchdog-s must be a number in (0, 86400] (got '')", number_error("").c_str());
  STRCMP_CONTAINS("(got ' 5')", number_error(" 5").c_str());
  STRCMP_CONTAINS("(got '5 ')", number_error("5 ").c_str());
}

TEST(CliOptions, NumbersAreRangeChecked) {
  STRCMP_CONTAINS("(got '-5')", number_error("-5").c_str());
  STRCMP_CONTAINS("(got '0')", number_error("0").c_str());
  STRCMP_CONTAINS("(got 'nan')", number_error("nan").c_str());
  STRCMP_CONTAINS("(got 'inf')", number_error("inf").c_str());
  STRCMP_CONTAINS("(got '1e999')", number_error("1e999").c_str());
  STRCMP_CONTAINS("(got '86400.5')", number_error("86400.5").c_str());
  STRCMP_EQUAL("", number_error("86400").c_str());
}

TEST(CliOptions, IntegersAreWholeAndInRange) {
  CHECK_EQUAL(3, cli::integer_option("--cpu", "3", 0, 1023));
  STRCMP_EQUAL("--cpu must be an integer in [0, 1023] (got '1.5')", integer_error("1.5").c_str());
  STRCMP_CONTAINS("(got '3x')", integer_error("3x").c_str());
  STRCMP_CONTAINS("(got '1024')", integer_error("1024").c_str());
  STRCMP_CONTAINS("(got '-1')", integer_error("-1").c_str());
  STRCMP_CONTAINS("(got '99999999999999999999')", integer_error("99999999999999999999").c_str());
  STRCMP_CONTAINS("(got '')", integer_error("").c_str());
}

TEST(CliOptions, TextsMustNotBeEmptyAndValuesMustBeThere) {
  STRCMP_EQUAL("out", cli::nonempty_option("--out", "out").c_str());
  try {
    cli::nonempty_option("--out", "");
    FAIL("expected an error");
  } catch (const cli::OptionError& e) {
    STRCMP_EQUAL("--out needs a non-empty value", e.what());
  }
  char a0[] = "prog", a1[] = "--out";
  char* argv[] = {a0, a1};
  int i = 1;
  try {
    cli::option_value(2, argv, i, "--out");
    FAIL("expected an error");
  } catch (const cli::OptionError& e) {
    STRCMP_EQUAL("--out needs a value", e.what());
  }
}

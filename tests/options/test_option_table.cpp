// The option table: text in, typed fields out, and one-line errors naming option and value.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <stdexcept>

#include "rheochaos/options/option_table.hpp"

namespace {

using rheochaos::options::Kind;
using rheochaos::options::OptionTable;

std::string error_of(OptionTable& t, const std::string& name, const std::vector<std::string>& values) {
  try {
    t.set(name, values);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(OptionTable, NumbersAreParsedAndMustBeFinite) {
  double x = 1.5;
  std::optional<double> maybe;
  OptionTable t;
  t.number("x", x, "an x");
  t.number("maybe", maybe, "unset until given");
  EXPECT_EQ(t.find("x")->shown_default, "1.5");
  EXPECT_EQ(t.find("maybe")->shown_default, "");
  t.set("x", {"2.25"});
  t.set("maybe", {"-3"});
  EXPECT_EQ(x, 2.25);
  EXPECT_EQ(maybe, -3.0);
  EXPECT_EQ(error_of(t, "x", {"inf"}), "--x: value inf is not a finite number");
  EXPECT_EQ(error_of(t, "x", {"nan"}), "--x: value nan is not a finite number");
  EXPECT_EQ(error_of(t, "x", {"2.5abc"}), "--x: '2.5abc' is not a number");
  EXPECT_EQ(error_of(t, "x", {""}), "--x: empty value");
  EXPECT_EQ(error_of(t, "x", {"1", "2"}), "--x: takes one value, not 2");
  EXPECT_EQ(x, 2.25) << "a refused value leaves the field as it was";
}

TEST(OptionTable, IntegersRespectTheirTypesRange) {
  int n = 3;
  std::uint64_t seed = 1;
  std::size_t count = 7;
  OptionTable t;
  t.integer("n", n, "signed");
  t.integer("seed", seed, "unsigned 64 bit");
  t.integer("count", count, "size");
  EXPECT_EQ(t.find("n")->kind, Kind::integer);
  t.set("n", {"-12"});
  t.set("seed", {"18446744073709551615"});
  t.set("count", {"0"});
  EXPECT_EQ(n, -12);
  EXPECT_EQ(seed, UINT64_MAX);
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(error_of(t, "n", {"1.5"}), "--n: '1.5' is not a whole number");
  EXPECT_EQ(error_of(t, "n", {"3000000000"}), "--n: '3000000000' is out of range");
  EXPECT_EQ(error_of(t, "seed", {"-1"}), "--seed: '-1' is not a whole number >= 0");
  EXPECT_EQ(error_of(t, "seed", {"18446744073709551616"}), "--seed: '18446744073709551616' is out of range");
}

TEST(OptionTable, TextWithChoicesRefusesOthersAndNamesThem) {
  std::string bc = "walls";
  OptionTable t;
  t.text("bc", bc, "Boundary condition", {"walls", "top"});
  EXPECT_EQ(t.find("bc")->help, "Boundary condition: walls | top") << "the choices are shown where the help lacks them";
  t.set("bc", {"top"});
  EXPECT_EQ(bc, "top");
  EXPECT_EQ(error_of(t, "bc", {"rate"}), "--bc: 'rate' is not one of walls | top");
}

TEST(OptionTable, FlagsMayBeNegatedAndTakeTrueOrFalse) {
  bool resume = false, plot = true;
  OptionTable t;
  t.flag("resume", resume, "Continue");
  t.flag("no-plot", plot, "No figure", /*negated=*/true);
  t.set("resume", {});
  t.set("no-plot", {"true"});
  EXPECT_TRUE(resume);
  EXPECT_FALSE(plot);
  t.set("resume", {"false"});
  t.set("no-plot", {"false"});
  EXPECT_FALSE(resume);
  EXPECT_TRUE(plot);
  EXPECT_EQ(error_of(t, "resume", {"yes"}), "--resume: 'yes' is not true or false");
}

TEST(OptionTable, ListsReplaceTheDefaultsAndMayBeEmptyOnlyWhereAllowed) {
  std::vector<double> lengths{2, 5}, rates{1e-3};
  OptionTable t;
  t.numbers("length", lengths, "Sizes", /*may_be_empty=*/true);
  t.numbers("rates", rates, "Rates");
  EXPECT_EQ(t.find("length")->help, "Sizes (default: 2 5)");
  t.set("length", {"3", "4", "7"});
  EXPECT_EQ(lengths, (std::vector<double>{3, 4, 7}));
  t.set("length", {""});  // given without values
  EXPECT_TRUE(lengths.empty());
  EXPECT_EQ(error_of(t, "rates", {""}), "--rates: needs at least one value");
  EXPECT_EQ(error_of(t, "rates", {"1", "x"}), "--rates: 'x' is not a number");
  EXPECT_EQ(rates, (std::vector<double>{1e-3}));
}

TEST(OptionTable, GroupsUnknownNamesAndDuplicates) {
  double a = 0, b = 0;
  OptionTable t;
  t.number("a", a, "first");
  t.group("Numerics");
  t.number("b", b, "second");
  EXPECT_EQ(t.find("a")->group, "Options");
  EXPECT_EQ(t.find("b")->group, "Numerics");
  EXPECT_EQ(error_of(t, "c", {"1"}), "unknown option 'c'");
  EXPECT_THROW(t.number("a", b, "again"), std::logic_error);
}

}  // namespace

// Config files and stored options set a table by name; given values win; a key that does not
// fit is one message naming the source and the key.
#include <gtest/gtest.h>

#include <stdexcept>

#include "rheochaos/options/option_file.hpp"

namespace {

using rheochaos::options::OptionTable;
namespace options = rheochaos::options;

struct Fields {
  double phi = 0.7975;
  int points = 100;
  bool resume = false;
  std::string bc = "walls", file;
  std::vector<double> lengths{2, 5};
  OptionTable table;
  Fields() {
    table.positional("file", file, "input");
    table.number("phi", phi, "packing");
    table.integer("points", points, "nodes");
    table.flag("resume", resume, "continue");
    table.text("bc", bc, "boundary", {"walls", "top"});
    table.numbers("length", lengths, "sizes", /*may_be_empty=*/true);
  }
};

std::string error_of(OptionTable& t, const std::string& text) {
  try {
    options::apply_config_text(t, text, "case.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigText, KeysSetOptionsAndSubTablesOnlyGroupThem) {
  Fields f;
  options::apply_config_text(f.table, "phi = 0.81\n[numerics]\npoints = 64\nresume = true\nlength = []\n", "case.toml");
  EXPECT_EQ(f.phi, 0.81);
  EXPECT_EQ(f.points, 64);
  EXPECT_TRUE(f.resume);
  EXPECT_TRUE(f.lengths.empty());
}

TEST(ConfigText, TheCommandLineWins) {
  Fields f;
  f.table.set("phi", {"0.79"});
  options::apply_config_text(f.table, "phi = 0.81\nbc = \"top\"\n", "case.toml");
  EXPECT_EQ(f.phi, 0.79);
  EXPECT_EQ(f.bc, "top");
}

TEST(ConfigText, KeysThatDoNotFitAreOneMessageNamingTheKey) {
  Fields f;
  EXPECT_EQ(error_of(f.table, "phi = \"x\""), "case.toml: key 'phi' must be a number, not 'x'");
  EXPECT_EQ(error_of(f.table, "points = 1.5"), "case.toml: key 'points': --points: '1.5' is not a whole number");
  EXPECT_EQ(error_of(f.table, "resume = 1"), "case.toml: key 'resume' must be true or false, not 1");
  EXPECT_EQ(error_of(f.table, "bc = \"\""), "case.toml: key 'bc' is an empty string");
  EXPECT_EQ(error_of(f.table, "bc = [\"walls\"]"), "case.toml: key 'bc' takes one value, not the list [ 'walls' ]");
  EXPECT_EQ(error_of(f.table, "colour = 1"), "case.toml: unknown key 'colour'");
  EXPECT_EQ(error_of(f.table, "file = \"x\""), "case.toml: unknown key 'file'") << "positionals are not keys";
  EXPECT_EQ(error_of(f.table, "phi = 0.8\n[a]\nphi = 0.8"), "case.toml: key 'phi' given twice");
  EXPECT_EQ(error_of(f.table, "[phi]\nx = 1"), "case.toml: key 'phi' must be a value, not a table");
  EXPECT_EQ(error_of(f.table, "phi = = 1").rfind("case.toml: malformed TOML at line 1", 0), 0u);
}

TEST(StoredOptions, RoundTripTakesBackWhatWasGivenExceptTheExcluded) {
  Fields first;
  first.table.set("phi", {"0.805"});
  first.table.set("length", {"3", "4"});
  first.table.set("resume", {"true"});
  const std::string stored = options::given_options(first.table, {"resume"});
  Fields resumed;
  resumed.table.set("points", {"32"});
  options::apply_given_options(resumed.table, stored, "checkpoint options");
  EXPECT_EQ(resumed.phi, 0.805);
  EXPECT_EQ(resumed.lengths, (std::vector<double>{3, 4}));
  EXPECT_FALSE(resumed.resume);
  EXPECT_EQ(resumed.points, 32);
  Fields other;
  other.table.set("phi", {"0.8"});
  options::apply_given_options(other.table, stored, "checkpoint options");
  EXPECT_EQ(other.phi, 0.8) << "given now wins over stored";
  EXPECT_THROW(options::apply_given_options(other.table, "colour = [\"red\"]", "checkpoint options"),
               std::invalid_argument);
}

}  // namespace

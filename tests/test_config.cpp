// Config trees: locations, extends merging, --set overrides, parameter declarations.
#include <gtest/gtest.h>

#include <hebbsim/params.hpp>

#include "test_support.hpp"

using namespace hebbsim;
using namespace hebbsim::test;

TEST(Config, ExtendsMergesMapsKeyByKey) {
  Node n = load_experiment(kTables + "/experiments/child.yaml");
  EXPECT_EQ(n.at("experiment").text(), "good");
  EXPECT_EQ(n.at("plugins").at("task").at("params").at("p_success").as_double(), 0.9);
  EXPECT_EQ(n.at("plugins").at("task").at("params").at("label").text(),
            "hello");  // kept from the base
  EXPECT_EQ(n.at("phases").at("test").at("attempts").as_int(), 2);
  EXPECT_EQ(n.at("phases").at("test").at("takeover_s").as_double(), 1.0);
  EXPECT_FALSE(n.has("extends"));
  // Values remember the file that set them.
  EXPECT_NE(n.at("phases").at("test").at("attempts").where().file.find("child.yaml"),
            std::string::npos);
  EXPECT_NE(n.at("phases").at("test").at("takeover_s").where().file.find("good.yaml"),
            std::string::npos);
}

TEST(Config, SetOverridesAnyKey) {
  Node n = load_experiment(
      kTables + "/experiments/good.yaml",
      {"plugins.task.params.p_success=0.25", "phases.extra.attempts=3", "seed=[1, 2]"});
  EXPECT_EQ(n.at("plugins").at("task").at("params").at("p_success").as_double(), 0.25);
  EXPECT_EQ(n.at("phases").at("extra").at("attempts").as_int(), 3);
  EXPECT_EQ(n.at("seed").as_doubles(), (std::vector<double>{1, 2}));
  EXPECT_THROW(load_experiment(kTables + "/experiments/good.yaml", {"novalue"}), ConfigError);
}

TEST(Config, ResolvedYamlRoundTrips) {
  Node n = load_experiment(kTables + "/experiments/child.yaml");
  Node again = parse_yaml_string(n.to_yaml(), "resolved");
  EXPECT_EQ(again.to_yaml(), n.to_yaml());
}

TEST(Config, ClosestMatchSuggestsNearNamesOnly) {
  EXPECT_EQ(closest_match("sead", {"seed", "scene", "phases"}), "seed");
  EXPECT_EQ(closest_match("zzzzzz", {"seed", "scene"}), "");
}

TEST(Params, DefaultsTypesAndRequiredKeys) {
  std::vector<ParamSpec> specs = {{"eta", ParamType::Double, "0.01", "rate"},
                                  {"delays", ParamType::Doubles, "[0, 1.5, 3]", "s"},
                                  {"name", ParamType::String, "", "required"}};
  Params p(specs, parse_yaml_string("{name: x}", "t"), "net");
  EXPECT_EQ(p.get_double("eta"), 0.01);
  EXPECT_EQ(p.get_doubles("delays"), (std::vector<double>{0, 1.5, 3}));
  EXPECT_FALSE(p.given("eta"));
  EXPECT_TRUE(p.given("name"));
  EXPECT_THROW(Params(specs, parse_yaml_string("{}", "t"), "net"), ConfigError);
  EXPECT_THROW(Params(specs, parse_yaml_string("{name: x, delays: 3x}", "t"), "net"), ConfigError);
  try {
    Params(specs, parse_yaml_string("{name: x,\n etaa: 1}", "f.yaml"), "net");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 2);
    EXPECT_NE(std::string(e.what()).find("did you mean 'eta'?"), std::string::npos);
  }
}

// The --vary arguments: values as lists and ranges, their check against the job's value, and the
// grid (or the pairs of --zip) in a fixed order.
#include "sweep/vary.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace wiresim::sweep {
namespace {

using Strings = std::vector<std::string>;

const char* kJob = R"(cables:
  - name: rope
    length: 1.2
    model: torsion
    attachments:
      - {name: a, position: [0, 0, 0]}
    contact: {enabled: false, smoothing: auto}
limits: {min_bend_radius: 10d}
)";

std::string message_of(const std::string& argument) {
  const YAML::Node root = YAML::Load(kJob);
  try {
    (void)check_vary(root, parse_vary_argument(argument), "job.yaml");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(VaryValues, ListsKeepTheValuesAsWritten) {
  EXPECT_EQ(parse_values("3.8,4.0, 4.2", "p"), (Strings{"3.8", "4.0", "4.2"}));
  EXPECT_EQ(parse_values("auto", "p"), (Strings{"auto"}));
}

TEST(VaryValues, RangesIncludeBothEndsWithoutRoundOffNoise) {
  EXPECT_EQ(parse_values("3.6:4.4:9", "p"),
            (Strings{"3.6", "3.7", "3.8", "3.9", "4", "4.1", "4.2", "4.3", "4.4"}));
  EXPECT_EQ(parse_values("1000:1400:5", "p"), (Strings{"1000", "1100", "1200", "1300", "1400"}));
  EXPECT_EQ(parse_values("1:-1:3", "p"), (Strings{"1", "0", "-1"}));
  EXPECT_EQ(parse_values("2:2:1", "p"), (Strings{"2"}));
}

TEST(VaryValues, EmptyOrBrokenValuesAreRejectedWithThePath) {
  for (const char* bad :
       {"", "1,,2", "1,", "3:4:0", "3:4:-2", "3:4:x", "3:4:2.5", "a:4:3", "3:4:1", "1:2:100000"}) {
    try {
      (void)parse_values(bad, "cables[0].length");
      ADD_FAILURE() << bad;
    } catch (const VaryError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--vary cables[0].length: ", 0), 0u) << e.what();
    }
  }
  try {
    (void)parse_values("3:4:0", "cables[0].length");
  } catch (const VaryError& e) {
    EXPECT_NE(std::string(e.what()).find("the range '3:4:0' is empty"), std::string::npos);
  }
}

TEST(VaryCheck, ValuesMustHaveTheTypeOfTheJobsValue) {
  EXPECT_NE(message_of("cables[0].length=1.0,abc")
                .find("cables[0].length is the number 1.2, so its values must be numbers; 'abc' "
                      "is not a number"),
            std::string::npos);
  EXPECT_NE(message_of("cables[0].contact.enabled=no")
                .find("is the boolean false, so its values must be true or false; got 'no'"),
            std::string::npos);
  EXPECT_NE(message_of("cables[0].model=1:3:3")
                .find("a range needs a number, but cables[0].model is the text 'torsion'"),
            std::string::npos);
  EXPECT_NE(message_of("cables[0].attachments[0].position=1,2")
                .find("is a list of 3 items [0, 0, 0]; --vary sets one value: vary an item, e.g. "
                      "cables[0].attachments[0].position[0]"),
            std::string::npos);
  EXPECT_NE(message_of("cables[0].contact=1")
                .find("is a mapping with the keys 'enabled', 'smoothing'; --vary sets one value"),
            std::string::npos);
  // Text takes anything: `auto` or a number, `10d` or another diameter factor.
  EXPECT_EQ(message_of("cables[0].contact.smoothing=auto,0.002"), "");
  EXPECT_EQ(message_of("limits.min_bend_radius=8d,10d,0.4"), "");
  EXPECT_EQ(message_of("cables[0].length=1.0:1.4:3"), "");
}

TEST(VaryCheck, TheArgumentNeedsPathAndValues) {
  EXPECT_NE(message_of("cables[0].length").find("expected PATH=VALUES"), std::string::npos);
  EXPECT_NE(message_of("cables[0].length=").find("no values after '='"), std::string::npos);
  const VaryArgument a = parse_vary_argument("cables[0].attachments[name=a].position[1]=1,2");
  EXPECT_EQ(a.path.text, "cables[0].attachments[name=a].position[1]");
  EXPECT_EQ(a.values_text, "1,2");
  const YAML::Node root = YAML::Load(kJob);
  const Vary v = check_vary(root, a, "job.yaml");
  EXPECT_EQ(v.indexed_path, "cables[0].attachments[0].position[1]");
  EXPECT_EQ(v.job_value, "0");
  EXPECT_EQ(v.type, ScalarType::kNumber);
}

Vary vary(const std::string& path, Strings values) {
  Vary v;
  v.path = path;
  v.indexed_path = path;
  v.values = std::move(values);
  return v;
}

TEST(VaryGrid, TheFirstKeyChangesSlowest) {
  const std::vector<Variant> g =
      make_variants({vary("a", {"1", "2", "3"}), vary("b", {"x", "y"})}, false);
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0].id, "v000");
  EXPECT_EQ(g[5].id, "v005");
  EXPECT_EQ(g[0].values, (Strings{"1", "x"}));
  EXPECT_EQ(g[1].values, (Strings{"1", "y"}));
  EXPECT_EQ(g[2].values, (Strings{"2", "x"}));
  EXPECT_EQ(g[5].values, (Strings{"3", "y"}));
}

TEST(VaryGrid, ZipPairsTheValues) {
  const std::vector<Variant> z =
      make_variants({vary("a", {"1", "2"}), vary("b", {"x", "y"})}, true);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_EQ(z[1].values, (Strings{"2", "y"}));
  EXPECT_THROW((void)make_variants({vary("a", {"1", "2"}), vary("b", {"x"})}, true), VaryError);
}

TEST(VaryGrid, OneKeyTwiceOrTooManyVariantsIsBadInput) {
  EXPECT_THROW((void)make_variants({vary("a", {"1"}), vary("a", {"2"})}, false), VaryError);
  Strings many(200, "1");
  EXPECT_THROW((void)make_variants({vary("a", many), vary("b", many)}, false), VaryError);
}

}  // namespace
}  // namespace wiresim::sweep

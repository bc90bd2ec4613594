// The typed YAML access layer under the section parsers.
#include "job/yaml_reader.h"

#include <gtest/gtest.h>

namespace wiresim::job_detail {
namespace {

TEST(JobYamlValue, AssignmentRebindsAndLeavesTheDocumentAlone) {
  // A plain YAML::Node assignment would overwrite the node "a" refers to with "b"'s content.
  const YAML::Node doc = YAML::Load("a: 1\nb: 2\n");
  Value v(doc["a"], "a", YAML::Mark());
  const Value w(doc["b"], "b", YAML::Mark());
  v = w;
  EXPECT_EQ(v.node.Scalar(), "2");
  EXPECT_EQ(v.path, "b");
  EXPECT_EQ(doc["a"].Scalar(), "1");
}

TEST(JobYamlValue, DescribeNamesWhatWasFound) {
  EXPECT_EQ(describe(YAML::Load("abc")), "a string 'abc'");
  EXPECT_EQ(describe(YAML::Load("'5'")), "a string '5'");
  EXPECT_EQ(describe(YAML::Load("5e3")), "the number 5e3");
  EXPECT_EQ(describe(YAML::Load("true")), "the boolean true");
  EXPECT_EQ(describe(YAML::Load("[1]")), "a sequence of 1 item");
  EXPECT_EQ(describe(YAML::Load("{a: 1}")), "a mapping");
  EXPECT_EQ(describe(YAML::Load("~")), "an empty value");
}

TEST(JobYamlValue, NumbersAreFiniteAndPlain) {
  Diagnostics diag("t.yaml");
  const YAML::Node doc = YAML::Load("[+2.5, 1e3, .inf, nan, '7', 0x10]");
  const auto at = [&](std::size_t i) { return Value(doc[i], "x", YAML::Mark()); };
  EXPECT_EQ(read_number(diag, at(0)), 2.5);
  EXPECT_EQ(read_number(diag, at(1)), 1000.0);
  EXPECT_EQ(diag.count(), 0u);
  EXPECT_FALSE(read_number(diag, at(2)));  // YAML's .inf: not a finite number
  EXPECT_FALSE(read_number(diag, at(3)));
  EXPECT_FALSE(read_number(diag, at(4)));  // quoted: a string
  EXPECT_FALSE(read_number(diag, at(5)));  // hexadecimal is not accepted
  EXPECT_EQ(diag.count(), 4u);
}

}  // namespace
}  // namespace wiresim::job_detail

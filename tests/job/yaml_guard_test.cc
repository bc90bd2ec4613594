// Files that are not well-formed YAML, or that would cost unbounded time or memory to load,
// are rejected before a node tree is built.
#include <chrono>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;

TEST(JobYamlGuard, UnclosedBracketGivesTheParsersPosition) {
  // yaml-cpp notices the missing ']' at the next line's first token.
  expect_single_error("cables: [1, 2\nname: x\n", 2, 5, "",
                      "YAML syntax error: end of sequence flow not found");
}

TEST(JobYamlGuard, BadIndentation) {
  expect_single_error("cables:\n  - name: c\n   length: 2\n", 3, 4, "",
                      "YAML syntax error: end of sequence not found");
}

TEST(JobYamlGuard, BillionLaughsIsRejectedQuickly) {
  // Nine levels of nine aliases: 9^9 scalars if expanded. The expansion budget runs out on
  // line 6, at the first alias whose subtree pushes the total over 100000 nodes.
  const std::string bomb = R"(a: &a [x, x, x, x, x, x, x, x, x]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
cables: *i
)";
  const auto start = std::chrono::steady_clock::now();
  expect_single_error(bomb, 6, 8, "", "aliases expand to more than 100000 nodes");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(JobYamlGuard, TooManyAliasUses) {
  std::string yaml = "x-v: &v 1\nx-list: [";
  for (int i = 0; i < 300; ++i) yaml += "*v, ";
  yaml += "]\n";
  // The 257th alias: "x-list: [" is 9 characters, each "*v, " 4.
  expect_single_error(yaml, 2, 10 + 256 * 4, "", "more than 256 alias uses");
}

TEST(JobYamlGuard, DeepNesting) {
  const std::string yaml = "cables: " + std::string(100, '[') + std::string(100, ']') + "\n";
  // The root mapping is level 1, so the 32nd '[' (column 9 + 31) opens level 33.
  expect_single_error(yaml, 1, 40, "", "nested deeper than 32 levels");
}

TEST(JobYamlGuard, AliasInsideItsOwnAnchor) {
  expect_single_error("cables: &a [*a]\n", 1, 13, "", "recursive alias");
}

TEST(JobYamlGuard, OneDocumentPerFile) {
  const std::string yaml = std::string(test::kWorldJob) + "---\nname: second\n";
  expect_single_error(yaml, 9, 1, "", "found a second one");
}

TEST(JobYamlGuard, SizeCap) {
  const std::string yaml = std::string(test::kWorldJob) + "# " + std::string(5u << 20, 'x') + "\n";
  const auto errors = test::job_errors(yaml);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].mark.line, 0);  // a file-level problem: no position
  EXPECT_EQ(format_diagnostic(errors[0]).rfind("bad.yaml: file is ", 0), 0u) << errors[0].message;
}

}  // namespace
}  // namespace wiresim

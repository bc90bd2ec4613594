// Key paths as the job's messages write them, and their lookup in a job's YAML tree: the node
// found, or a message naming the path and what the job has there.
#include "sweep/key_path.h"

#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace wiresim::sweep {
namespace {

const char* kJob = R"(name: rope
cables:
  - name: rope
    length: 1.2
    attachments:
      - {name: a, position: [0, 0, 0]}
      - {name: b, position: [1, 0, 0], s: 1.2}
    contact: {enabled: false}
solver: {init_steps: 10}
)";

std::string message_of(const YAML::Node& root, const std::string& path) {
  try {
    (void)resolve_key_path(root, parse_key_path(path), "job.yaml");
  } catch (const KeyPathError& e) {
    return e.what();
  }
  return "";
}

TEST(KeyPath, ParsesKeysIndexesAndSelections) {
  const KeyPath p = parse_key_path("cables[0].attachments[name=forearm_clamp].position[2]");
  ASSERT_EQ(p.segments.size(), 6u);
  EXPECT_EQ(p.segments[0].key, "cables");
  EXPECT_EQ(p.segments[1].kind, KeySegment::Kind::kIndex);
  EXPECT_EQ(p.segments[1].index, 0u);
  EXPECT_EQ(p.segments[3].kind, KeySegment::Kind::kSelect);
  EXPECT_EQ(p.segments[3].key, "name");
  EXPECT_EQ(p.segments[3].value, "forearm_clamp");
  EXPECT_EQ(p.segments[5].index, 2u);
  EXPECT_EQ(parse_key_path("x-note").segments[0].key, "x-note");
}

TEST(KeyPath, RejectsWhatIsNoKeyPath) {
  for (const char* bad : {"", "cables[", "cables[x]", "cables[-1]", "cables..length", ".length",
                          "cables[0]length", "cables[=a]", "cables[name=]", "a b"}) {
    EXPECT_THROW((void)parse_key_path(bad), KeyPathError) << bad;
  }
  try {
    (void)parse_key_path("cables[0.length");
  } catch (const KeyPathError& e) {
    EXPECT_NE(std::string(e.what()).find("has no closing ']'"), std::string::npos) << e.what();
  }
}

TEST(KeyPath, FindsTheNodeWithoutChangingTheTree) {
  const YAML::Node root = YAML::Load(kJob);
  const ResolvedKey s =
      resolve_key_path(root, parse_key_path("cables[0].attachments[name=b].s"), "job.yaml");
  EXPECT_EQ(s.node.Scalar(), "1.2");
  EXPECT_EQ(s.indexed_path, "cables[0].attachments[1].s");
  const ResolvedKey x =
      resolve_key_path(root, parse_key_path("cables[0].attachments[1].position[0]"), "job.yaml");
  EXPECT_EQ(x.node.Scalar(), "1");
  EXPECT_THROW((void)resolve_key_path(root, parse_key_path("cables[0].radius"), "job.yaml"),
               KeyPathError);
  // yaml-cpp's operator[] would have added the missing key.
  EXPECT_EQ(YAML::Dump(root), YAML::Dump(YAML::Load(kJob)));
}

TEST(KeyPath, AMissingKeyNamesTheKeysThereAndTheNearestOne) {
  const YAML::Node root = YAML::Load(kJob);
  const std::string m = message_of(root, "cables[0].lenght");
  EXPECT_NE(m.find("--vary cables[0].lenght: cables[0] has no key 'lenght' (did you mean "
                   "'length'?); its keys are 'name', 'length', 'attachments', 'contact'"),
            std::string::npos)
      << m;
  try {
    (void)resolve_key_path(root, parse_key_path("solver.max_iterations"), "job.yaml");
    FAIL();
  } catch (const KeyPathError& e) {
    EXPECT_EQ(e.where().file, "job.yaml");
    EXPECT_EQ(e.where().key_path, "solver");
    EXPECT_EQ(e.where().line, 9);
    EXPECT_NE(std::string(e.what()).find("'init_steps'"), std::string::npos);
  }
  EXPECT_NE(message_of(root, "solvr.x")
                .find("the job (top level) has no key 'solvr' (did you "
                      "mean 'solver'?)"),
            std::string::npos);
}

TEST(KeyPath, AnIndexPastTheEndNamesTheItems) {
  const YAML::Node root = YAML::Load(kJob);
  EXPECT_NE(message_of(root, "cables[1].length")
                .find("cables has 1 item, cables[0] (named 'rope'); there is no cables[1]"),
            std::string::npos)
      << message_of(root, "cables[1].length");
  EXPECT_NE(message_of(root, "cables[0].attachments[0].position[3]")
                .find("cables[0].attachments[0].position has 3 items, "
                      "cables[0].attachments[0].position[0] to "
                      "cables[0].attachments[0].position[2]; there is no "
                      "cables[0].attachments[0].position[3]"),
            std::string::npos);
}

TEST(KeyPath, ASelectionNamesTheValuesThere) {
  const YAML::Node root = YAML::Load(kJob);
  const std::string m = message_of(root, "cables[0].attachments[name=c].s");
  EXPECT_NE(m.find("cables[0].attachments has no item with name 'c'; its items' names are 'a', "
                   "'b'"),
            std::string::npos)
      << m;
}

TEST(KeyPath, TheWrongKindOfNodeIsNamed) {
  const YAML::Node root = YAML::Load(kJob);
  EXPECT_NE(message_of(root, "cables[0].length.x")
                .find("cables[0].length is the number 1.2, not a mapping: it has no key 'x'"),
            std::string::npos);
  EXPECT_NE(message_of(root, "solver[0]")
                .find("solver is a mapping with the keys "
                      "'init_steps', not a list"),
            std::string::npos)
      << message_of(root, "solver[0]");
  EXPECT_NE(message_of(root, "cables.length").find("cables is a list of 1 item, not a mapping"),
            std::string::npos)
      << message_of(root, "cables.length");
}

}  // namespace
}  // namespace wiresim::sweep

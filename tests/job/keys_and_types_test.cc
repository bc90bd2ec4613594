// Mistakes any mapping can have: unknown, misspelt, missing, repeated keys and values of the
// wrong type, each reported at the offending key or value with its key path.
#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::job_errors;

TEST(JobKeys, MisspeltKeySuggestsTheKnownOneAndIsNotAlsoReportedMissing) {
  expect_single_error(R"(cables:
  - name: c
    length: 2
    radus: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
)",
                      4, 5, "cables[0].radus", "unknown key 'radus' (did you mean 'radius'?)");
}

TEST(JobKeys, UnknownKeyWithoutNearMatchListsTheKnownKeys) {
  const std::string yaml = std::string(test::kWorldJob) + "colour: red\n";
  expect_single_error(yaml, 9, 1, "colour", "unknown key 'colour'; expected 'name', 'description'");
}

TEST(JobKeys, MissingRequiredKeyPointsAtItsMapping) {
  expect_single_error(R"(cables:
  - name: c
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
)",
                      2, 5, "cables[0].length", "missing required key 'length'");
}

TEST(JobKeys, MissingCablesAtTopLevel) {
  expect_single_error("name: nothing\n", 1, 1, "cables", "missing required key 'cables'");
}

TEST(JobKeys, DuplicateKeyNamesTheFirstLine) {
  expect_single_error(R"(cables:
  - name: c
    length: 2
    radius: 0.01
    length: 3
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
)",
                      5, 5, "cables[0].length", "given twice (first on line 3)");
}

TEST(JobTypes, WordWhereANumberBelongs) {
  expect_single_error(R"(cables:
  - name: c
    length: 2
    radius: 0.01
    youngs_modulus: abc
    attachments:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
)",
                      5, 21, "cables[0].youngs_modulus", "expected a number, got a string 'abc'");
}

TEST(JobTypes, QuotedNumberIsAString) {
  expect_single_error(R"(cables:
  - name: c
    length: "2"
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
)",
                      3, 13, "cables[0].length", "expected a number, got a string '2'");
}

TEST(JobTypes, VectorOfWrongSizeAndBadComponent) {
  const auto errors = job_errors(R"(cables:
  - name: c
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0]}
      - {position: [1, x, 0]}
)");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(format_diagnostic(errors[0]),
            "bad.yaml:7:20: cables[0].attachments[0].position: expected a sequence of 3 numbers, "
            "got a sequence of 2 items");
  EXPECT_EQ(format_diagnostic(errors[1]),
            "bad.yaml:8:24: cables[0].attachments[1].position[1]: expected a number, got a string "
            "'x'");
}

TEST(JobTypes, EmptyValueIsReportedAtItsKey) {
  // yaml-cpp marks an empty value at the next token; the message must point at the key.
  expect_single_error(R"(cables:
  - name: c
    length: 2
    radius:
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
)",
                      4, 5, "cables[0].radius", "expected a number, got an empty value");
}

TEST(JobTypes, SequenceWhereAMappingBelongs) {
  const std::string yaml = std::string(test::kWorldJob) + "solver: [1, 2]\n";
  expect_single_error(yaml, 9, 9, "solver", "expected a mapping, got a sequence of 2 items");
}

TEST(JobTypes, BooleansAreTrueOrFalseOnly) {
  const std::string yaml = std::string(test::kWorldJob) + "render: {enabled: yes}\n";
  expect_single_error(yaml, 9, 19, "render.enabled", "expected true or false, got a string 'yes'");
}

TEST(JobTypes, RenderViewerIsABooleanOnByDefault) {
  EXPECT_TRUE(parse_job(std::string(test::kWorldJob), "good.yaml").render.viewer);
  EXPECT_FALSE(parse_job(std::string(test::kWorldJob) + "render: {viewer: false}\n", "good.yaml")
                   .render.viewer);
  expect_single_error(std::string(test::kWorldJob) + "render: {viewer: yes}\n", 9, 18,
                      "render.viewer", "expected true or false, got a string 'yes'");
}

TEST(JobTypes, BadUnitsValueSuggests) {
  const std::string yaml = "units: {angle: degs}\n" + std::string(test::kWorldJob);
  expect_single_error(yaml, 1, 16, "units.angle",
                      "'degs' is not one of 'deg' or 'rad' (did you "
                      "mean 'deg'?)");
}

TEST(JobTypes, IntegerExpected) {
  const std::string yaml = std::string(test::kWorldJob) + "solver: {init_steps: 2.5}\n";
  expect_single_error(yaml, 9, 22, "solver.init_steps", "expected an integer, got the number 2.5");
}

TEST(JobTypes, EmptyFile) {
  expect_single_error("# nothing here\n", 1, 1, "", "the job file is empty");
}

TEST(JobKeys, ManyIndependentErrorsOfOneMappingAreAllReported) {
  const auto errors = job_errors(R"(cables:
  - name: c
    length: -2
    radius: 0
    youngs_modulus: abc
    elements: 0
    gauss_points: 13
    attachments:
      - {position: [0, 0, 0]}
      - {position: [1, 0, 0]}
)");
  ASSERT_EQ(errors.size(), 5u);
  EXPECT_EQ(errors[0].mark.key_path, "cables[0].length");
  EXPECT_EQ(errors[1].mark.key_path, "cables[0].radius");
  EXPECT_EQ(errors[2].mark.key_path, "cables[0].youngs_modulus");
  EXPECT_EQ(errors[3].mark.key_path, "cables[0].elements");
  EXPECT_EQ(errors[3].message, "must be between 1 and 100000, got 0");
  EXPECT_EQ(errors[4].mark.key_path, "cables[0].gauss_points");
  EXPECT_EQ(errors[4].message, "must be between 1 and 12, got 13");
}

TEST(JobKeys, ExtensionKeysAndMergeKeysShareSettings) {
  // x-* keys are ignored, so they can hold anchors; `<<` merges, and written keys win.
  const Job job = parse_job(R"(x-section: &section {radius: 0.01, youngs_modulus: 1.0e9, length: 2}
cables:
  - <<: *section
    name: a
    length: 3
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
  - <<: *section
    name: b
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
)",
                            "good.yaml");
  ASSERT_EQ(job.cables.size(), 2u);
  EXPECT_EQ(job.cables[0].length_m, 3.0);
  EXPECT_EQ(job.cables[1].length_m, 2.0);
  EXPECT_EQ(job.cables[1].radius_m, 0.01);
  EXPECT_EQ(job.name, "good");  // the file stem when `name:` is absent
}

}  // namespace
}  // namespace wiresim

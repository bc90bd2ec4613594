// Message format, ordering, and the "did you mean" helper.
#include <gtest/gtest.h>

#include "job/suggest.h"
#include "job_test_support.h"

namespace wiresim {
namespace {

TEST(JobDiagnostics, FormatWithAndWithoutPosition) {
  EXPECT_EQ(format_diagnostic({{"job.yaml", 3, 7, "cables[0].attachments[1].link"}, "bad"}),
            "job.yaml:3:7: cables[0].attachments[1].link: bad");
  EXPECT_EQ(format_diagnostic({{"job.yaml", 0, 0, ""}, "cannot read"}), "job.yaml: cannot read");
  EXPECT_EQ(format_diagnostic({{"job.yaml", 2, 1, ""}, "YAML syntax error"}),
            "job.yaml:2:1: YAML syntax error");
}

TEST(JobDiagnostics, WhatListsEveryProblemInFileOrder) {
  // The cables are parsed after the job's limits, yet their error comes first in what().
  const std::string yaml =
      test::with(test::kWorldJob, "radius: 0.01", "radius: -1") + "limits: {max_stress: -5}\n";
  try {
    (void)parse_job(yaml, "bad.yaml");
    FAIL() << "accepted";
  } catch (const JobError& e) {
    EXPECT_STREQ(e.what(),
                 "bad.yaml:4:13: cables[0].radius: must be positive, got -1\n"
                 "bad.yaml:9:22: limits.max_stress: must be positive, got -5");
    EXPECT_EQ(e.diagnostics().size(), 2u);
  }
}

TEST(JobDiagnostics, MissingFile) {
  try {
    (void)load_job("/nonexistent/wiresim/job.yaml");
    FAIL() << "accepted";
  } catch (const JobError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("/nonexistent/wiresim/job.yaml: cannot read the job file", 0),
        0u)
        << e.what();
  }
}

TEST(JobSuggest, EditDistance) {
  EXPECT_EQ(job_detail::edit_distance("radus", "radius"), 1u);
  EXPECT_EQ(job_detail::edit_distance("lenght", "length"), 2u);
  EXPECT_EQ(job_detail::edit_distance("", "abc"), 3u);
  EXPECT_EQ(job_detail::edit_distance("kitten", "sitting"), 3u);
}

TEST(JobSuggest, OnlyPlausibleTypos) {
  const std::vector<std::string_view> keys = {"length", "radius", "elements"};
  EXPECT_EQ(job_detail::closest_match("lenght", keys), "length");
  EXPECT_EQ(job_detail::closest_match("element", keys), "elements");
  EXPECT_FALSE(job_detail::closest_match("colour", keys));
  EXPECT_FALSE(job_detail::closest_match("ab", {"a"}));  // 1 edit of 2 letters is not a typo
}

}  // namespace
}  // namespace wiresim

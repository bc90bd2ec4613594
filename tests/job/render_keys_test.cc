// The render keys of the annotated frames: translucent links, the close_up view, and the colour
// field's default (the bend against its limit when one is set).
#include <gtest/gtest.h>

#include "job/load_job.h"
#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;

TEST(RenderKeys, TranslucentLinksAndTheCloseUpView) {
  const Job job = parse_job(
      std::string(test::kWorldJob) + "render: {translucent_links: true, views: [iso, close_up]}\n",
      "job.yaml");
  EXPECT_TRUE(job.render.translucent_links);
  ASSERT_EQ(job.render.cameras.size(), 2u);
  EXPECT_EQ(job.render.cameras[1].view, "close_up");
  EXPECT_FALSE(parse_job(std::string(test::kWorldJob), "job.yaml").render.translucent_links);
}

TEST(RenderKeys, BadValuesNameTheirPlace) {
  expect_single_error(std::string(test::kWorldJob) + "render: {translucent_links: 1}\n", 9, 29,
                      "render.translucent_links", "expected true or false, got the number 1");
  expect_single_error(std::string(test::kWorldJob) + "render: {views: [iso, closeup]}\n", 9, 23,
                      "render.views[1]",
                      "'closeup' is not one of 'iso', 'front', 'side', 'top' or 'close_up' (did "
                      "you mean 'close_up'?)");
}

TEST(RenderKeys, TheFieldDefaultsToTheBendWhenItHasALimit) {
  const std::string bend = std::string(test::kWorldJob) + "limits: {min_bend_radius: 0.2}\n";
  EXPECT_EQ(parse_job(bend, "job.yaml").render.field, ColourField::kBendUtilisation);
  EXPECT_EQ(parse_job(bend + "render: {every: 2}\n", "job.yaml").render.field,
            ColourField::kBendUtilisation);
  // Chosen in the job, or no bend limit: as written, stress by default.
  EXPECT_EQ(parse_job(bend + "render: {field: stress}\n", "job.yaml").render.field,
            ColourField::kStress);
  const std::string stress = std::string(test::kWorldJob) + "limits: {max_stress: 1.0e6}\n";
  EXPECT_EQ(parse_job(stress, "job.yaml").render.field, ColourField::kStress);
}

}  // namespace
}  // namespace wiresim

#include "sim/attachment_clearance.h"

#include <string>

#include <gtest/gtest.h>

#include "job/load_job.h"

namespace wiresim {
namespace {

// A 5 mm rope whose end attachment `b` sits at `end` near a ball of radius 0.1 m at the origin;
// b moves in +x over 1 s.
std::string ball_job(const std::string& end_at_0, const std::string& end_at_1) {
  return R"(name: clamp in a ball
bodies:
  - {name: ball, sphere: {center: [0, 0, 0], radius: 0.1}}
cables:
  - name: rope
    length: 1.0
    radius: 0.005
    youngs_modulus: 1.0e9
    attachments:
      - {name: a, position: [-0.6, 0, 0], tangent: [1, 0, 0]}
      - {name: b, path: [{time: 0, position: )" +
         end_at_0 + R"(}, {time: 1, position: )" + end_at_1 + R"(}]}
trajectory: {steps: 4}
)";
}

TEST(EmbeddedAttachments, DepthBodyAndTimeOfTheWorstOverlap) {
  // b passes from 0.2 m to 0.06 m from the centre: deepest at t = 1, 40 mm inside the surface,
  // 45 mm for the cable's surface.
  const Job job = parse_job(ball_job("[0, 0, 0.2]", "[0, 0, 0.06]"), "ball.yaml");
  const std::vector<EmbeddedAttachment> found = embedded_attachments(job, {0.0, 0.5, 1.0});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].cable, "rope");
  EXPECT_EQ(found[0].attachment, "b");
  EXPECT_EQ(found[0].body, "ball");
  EXPECT_NEAR(found[0].clearance_m, -0.045, 1e-12);
  EXPECT_EQ(found[0].time_s, 1.0);
  const std::string message = describe(found[0]);
  EXPECT_NE(message.find("'b' holds the cable 45.0 mm inside body 'ball' at t = 1.000 s"),
            std::string::npos)
      << message;
}

TEST(EmbeddedAttachments, AClampPressingTheJacketIsNotReported) {
  // The cable's surface 1 mm (a fifth of its radius) into the ball: a clamp on the surface.
  const Job touching = parse_job(ball_job("[0, 0, 0.104]", "[0, 0, 0.104]"), "ball.yaml");
  EXPECT_TRUE(embedded_attachments(touching, {0.0, 1.0}).empty());
  // 2 mm in (two fifths) is reported.
  const Job deeper = parse_job(ball_job("[0, 0, 0.103]", "[0, 0, 0.103]"), "ball.yaml");
  ASSERT_EQ(embedded_attachments(deeper, {0.0, 1.0}).size(), 1u);
  EXPECT_NEAR(embedded_attachments(deeper, {0.0}).front().clearance_m, -0.002, 1e-12);
}

}  // namespace
}  // namespace wiresim

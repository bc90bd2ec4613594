// The ParaView writer's documents, read back as the XML they are: the cable polyline through the
// element's Hermite curve (which reproduces a cubic exactly), its point data the section samples,
// the bodies posed, the collection's times and files. (tests/render/check_vtk.py has VTK itself
// read a run's files.)
#include "render/vtk_export.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wiresim::render {
namespace {

// VTK's binary format: base64 of a UInt32 byte count, then the 4-byte values (little-endian).
std::vector<std::uint32_t> decode_binary(const std::string& text) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  std::uint32_t group = 0;
  int bits = 0;
  for (const char c : text) {
    const size_t d = digits.find(c);
    if (d == std::string::npos) continue;  // blanks and the '=' padding
    group = (group << 6) | static_cast<std::uint32_t>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<unsigned char>((group >> bits) & 0xffu));
    }
  }
  std::vector<std::uint32_t> words;
  for (size_t i = 0; i + 3 < bytes.size(); i += 4) {
    words.push_back(std::uint32_t{bytes[i]} | std::uint32_t{bytes[i + 1]} << 8 |
                    std::uint32_t{bytes[i + 2]} << 16 | std::uint32_t{bytes[i + 3]} << 24);
  }
  EXPECT_FALSE(words.empty());
  if (!words.empty()) {
    EXPECT_EQ(words.front(), 4 * (words.size() - 1)) << "the byte count";
  }
  return words;
}

// The numbers of the DataArray named `name` (the first one, in document order), ASCII or binary.
std::vector<double> data_array(const std::string& doc, const std::string& name) {
  const std::string open = "Name=\"" + name + "\"";
  const size_t at = doc.find(open);
  if (at == std::string::npos) return {};
  const size_t tag = doc.rfind('<', at);
  const size_t begin = doc.find('>', at) + 1;
  const size_t end = doc.find("</DataArray>", begin);
  const std::string head = doc.substr(tag, begin - tag);
  std::vector<double> out;
  if (head.find("format=\"binary\"") != std::string::npos) {
    const bool floats = head.find("type=\"Float32\"") != std::string::npos;
    const std::vector<std::uint32_t> words = decode_binary(doc.substr(begin, end - begin));
    for (size_t i = 1; i < words.size(); ++i) {
      out.push_back(floats ? static_cast<double>(std::bit_cast<float>(words[i]))
                           : static_cast<double>(std::bit_cast<std::int32_t>(words[i])));
    }
    return out;
  }
  std::istringstream in(doc.substr(begin, end - begin));
  for (double x = 0.0; in >> x;) out.push_back(x);
  return out;
}

int attribute(const std::string& doc, const std::string& name) {
  std::smatch m;
  const std::regex re(name + "=\"([0-9]+)\"");
  return std::regex_search(doc, m, re) ? std::stoi(m[1]) : -1;
}

// r(s) = (s, s^2, s^3) on [0, 2]: a cubic, which the Hermite elements reproduce exactly.
Eigen::Vector3d cubic(double s) {
  return {s, s * s, s * s * s};
}
Eigen::Vector3d cubic_ds(double s) {
  return {1.0, 2.0 * s, 3.0 * s * s};
}

// Two elements of unequal length, a bend limit, a contact point; a box on link 0 that moves and
// a sphere fixed to the world; three motion steps.
ResultsFile two_element_run() {
  ResultsFile r;
  r.render.every = 2;
  ResultsCable c;
  c.name = "rope";
  c.radius_m = 0.01;
  c.length_m = 2.0;
  c.elements = 2;
  c.node_s_m = {0.0, 0.5, 2.0};
  c.attachments.push_back({"a", 0.0, kWorldLink, true, AttachmentKind::kClamp});
  c.model = CableModelKind::kTorsionFree;
  c.limits.min_bend_radius_m = 0.2;
  r.cables.push_back(c);
  WorldRecord& w = r.run.world;
  w.link_names = {"base"};
  WorldBody box;
  box.name = "box";
  box.shape = WorldShape::kBox;
  box.half_extents_m = {0.1, 0.2, 0.3};
  box.link = 0;
  box.moving = 0;
  w.bodies.push_back(box);
  WorldBody ball;
  ball.name = "ball";
  ball.shape = WorldShape::kSphere;
  ball.radius_m = 0.25;
  ball.X_WB.p_W = {1.0, 2.0, 3.0};
  w.bodies.push_back(ball);
  w.moving_bodies = 1;
  for (int k = 0; k < 4; ++k) {
    StepResult step;
    step.index = k;
    step.phase = k == 0 ? Phase::kInit : Phase::kMotion;
    step.time_s = 0.5 * k;
    CableStepResult cable;
    for (double s : c.node_s_m) {
      cable.nodes_W.push_back(cubic(s));
      cable.tangents_W.push_back(cubic_ds(s));
    }
    for (int i = 0; i <= 8; ++i) {
      SectionSample x;
      x.s_m = i < 4 ? 0.125 * i : 0.5 + 0.375 * (i - 4);
      x.stress_max_Pa = 1e6 * (k + i);
      x.bend_radius_m = i == 0 ? INFINITY : 0.1 * i;
      cable.sections.push_back(x);
    }
    ContactResult contact;
    contact.element = 1;
    contact.s_m = 1.3;  // nearest sample: 0.5 + 0.375 * 2 = 1.25, index 6
    contact.line_force_N_m = 42.0;
    cable.contact.push_back(contact);
    step.cables.push_back(cable);
    // The box turned by k * 30 degrees about z and lifted by k m.
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(k * M_PI / 6.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(0.0, 0.0, k);
    step.body_poses.push_back(RecordedPose::of(X));
    step.link_poses.push_back(RecordedPose::of(X));
    r.run.steps.push_back(step);
  }
  return r;
}

TEST(VtkExport, TheCableIsItsHermiteCurveAtTheSectionSamples) {
  const ResultsFile r = two_element_run();
  const StepResult& step = r.run.steps[2];
  const std::string doc = cables_vtp(r, step);
  EXPECT_NE(doc.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_EQ(attribute(doc, "NumberOfPoints"), 9);
  EXPECT_EQ(attribute(doc, "NumberOfLines"), 1);
  EXPECT_EQ(attribute(doc, "NumberOfPolys"), 0);
  const std::vector<double> s = data_array(doc, "s");
  const std::vector<double> points = data_array(doc, "Points");
  ASSERT_EQ(s.size(), 9u);
  ASSERT_EQ(points.size(), 27u);
  for (size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(s[i], step.cables[0].sections[i].s_m);
    const Eigen::Vector3d p(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    EXPECT_LT((p - cubic(s[i])).norm(), 1e-13) << "sample " << i;
  }
  const std::vector<double> stress = data_array(doc, "stress_max");
  ASSERT_EQ(stress.size(), 9u);
  EXPECT_EQ(stress[3], 1e6 * (2 + 3));
  const std::vector<double> bend = data_array(doc, "bend_utilisation");
  ASSERT_EQ(bend.size(), 9u);
  EXPECT_EQ(bend[0], 0.0);  // straight
  EXPECT_DOUBLE_EQ(bend[4], 0.2 / 0.4);
  EXPECT_EQ(data_array(doc, "utilisation"), bend);  // the only limit set
  EXPECT_TRUE(data_array(doc, "stress_utilisation").empty());
  EXPECT_TRUE(data_array(doc, "twist_rate").empty());  // the torsion-free rod has none
  const std::vector<double> contact = data_array(doc, "contact_line_force");
  ASSERT_EQ(contact.size(), 9u);
  for (size_t i = 0; i < 9; ++i) EXPECT_EQ(contact[i], i == 6 ? 42.0 : 0.0) << i;
  EXPECT_EQ(data_array(doc, "connectivity"), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(data_array(doc, "offsets"), std::vector<double>{9});
}

TEST(VtkExport, TwistRateOnlyWithTheRodWithTorsion) {
  ResultsFile r = two_element_run();
  r.cables[0].model = CableModelKind::kTorsion;
  EXPECT_EQ(data_array(cables_vtp(r, r.run.steps[1]), "twist_rate").size(), 9u);
}

TEST(VtkExport, BodiesArePosedPerStep) {
  const ResultsFile r = two_element_run();
  for (int k = 1; k <= 3; ++k) {
    const std::string doc = bodies_vtp(r, r.run.steps[k], true);
    EXPECT_EQ(attribute(doc, "NumberOfPolys"), 12);
    EXPECT_NE(doc.find("format=\"binary\""), std::string::npos);
    EXPECT_EQ(data_array(doc, "body"), std::vector<double>(12, 0.0));  // the box only
    const std::vector<double> p = data_array(doc, "Points");
    ASSERT_EQ(p.size() % 3, 0u);
    const Eigen::Isometry3d X_BW = r.run.steps[k].body_poses[0].isometry().inverse();
    for (size_t i = 0; i < p.size(); i += 3) {
      // Every corner back in the box frame is a corner of the box (floats: 1e-6).
      const Eigen::Vector3d q = X_BW * Eigen::Vector3d(p[i], p[i + 1], p[i + 2]);
      EXPECT_NEAR(std::abs(q.x()), 0.1, 1e-6);
      EXPECT_NEAR(std::abs(q.y()), 0.2, 1e-6);
      EXPECT_NEAR(std::abs(q.z()), 0.3, 1e-6);
    }
    const std::vector<double> connectivity = data_array(doc, "connectivity");
    EXPECT_EQ(connectivity.size(), 36u);
    EXPECT_EQ(data_array(doc, "offsets").back(), 36.0);
  }
  const std::string fixed = bodies_vtp(r, r.run.steps[1], false);
  EXPECT_GT(attribute(fixed, "NumberOfPolys"), 0);
  const std::vector<double> body = data_array(fixed, "body");
  EXPECT_EQ(body, std::vector<double>(body.size(), 1.0));  // the ball only
  const std::vector<double> p = data_array(fixed, "Points");
  for (size_t i = 0; i < p.size(); i += 3) {
    EXPECT_NEAR((Eigen::Vector3d(p[i], p[i + 1], p[i + 2]) - Eigen::Vector3d(1, 2, 3)).norm(), 0.25,
                1e-6);
  }
}

TEST(VtkExport, TheCollectionListsEveryNthMotionStepAndTheLast) {
  const ResultsFile r = two_element_run();
  EXPECT_EQ(vtk_steps(r), (std::vector<int>{1, 3}));  // motion steps 1, 2, 3: every 2nd, last
  const std::string pvd = vtk_collection(r, vtk_steps(r));
  EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);
  for (const char* line : {"<DataSet timestep=\"0.5\" part=\"0\" file=\"cables_00001.vtp\"/>",
                           "<DataSet timestep=\"0.5\" part=\"1\" file=\"bodies_00001.vtp\"/>",
                           "<DataSet timestep=\"0.5\" part=\"2\" file=\"world.vtp\"/>",
                           "<DataSet timestep=\"1.5\" part=\"0\" file=\"cables_00003.vtp\"/>",
                           "<DataSet timestep=\"1.5\" part=\"2\" file=\"world.vtp\"/>"}) {
    EXPECT_NE(pvd.find(line), std::string::npos) << line << "\n" << pvd;
  }
  EXPECT_EQ(pvd.find("00002"), std::string::npos);
}

TEST(VtkExport, AStepOfAnotherCableIsRefused) {
  ResultsFile r = two_element_run();
  r.run.steps[1].cables[0].nodes_W.pop_back();
  EXPECT_THROW((void)cables_vtp(r, r.run.steps[1]), std::invalid_argument);
}

}  // namespace
}  // namespace wiresim::render

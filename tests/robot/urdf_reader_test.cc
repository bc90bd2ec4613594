// URDF reading: every element the reader takes, in numbers; every error with its position.
#include "robot/urdf_reader.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "urdf_test_support.h"

namespace wiresim {
namespace {

using test::urdf_error;
using test::UrdfFolder;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two lines of header, then the body, then </robot>: line numbers in the tests count from here.
std::string robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "</robot>\n";
}

class UrdfReader : public UrdfFolder {};

TEST_F(UrdfReader, ReadsJointsWithOriginsAxesAndLimits) {
  const auto file = write("r.urdf", robot(R"(  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <link name="e"/>
  <joint name="j1" type="revolute">
    <parent link="a"/> <child link="b"/>
    <origin xyz="0.1 -0.2 +0.3" rpy="0 0 0"/>
    <axis xyz="0 0 -2"/>
    <limit effort="0" lower="-1.5" upper="2.5" velocity="3"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="b"/> <child link="c"/>
    <limit effort="1" velocity="0"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="c"/> <child link="d"/>
    <axis xyz="1 1 0"/>
    <limit upper="0.5" velocity="0.25"/>
  </joint>
  <joint name="j4" type="fixed">
    <parent link="d"/> <child link="e"/>
  </joint>
)"));
  const UrdfModel model = read_urdf(file);
  EXPECT_EQ(model.name, "r");
  ASSERT_EQ(model.links.size(), 5u);
  ASSERT_EQ(model.joints.size(), 4u);
  const UrdfJoint& j1 = model.joints[0];
  EXPECT_EQ(j1.type, UrdfJointType::kRevolute);
  EXPECT_EQ(j1.parent_link, 0);
  EXPECT_EQ(j1.child_link, 1);
  EXPECT_EQ(j1.X_PJ.translation(), Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_TRUE(j1.X_PJ.linear().isIdentity(0.0));
  EXPECT_EQ(j1.axis, Eigen::Vector3d(0, 0, -1));  // normalised
  EXPECT_EQ(j1.lower, -1.5);
  EXPECT_EQ(j1.upper, 2.5);
  EXPECT_EQ(j1.max_speed, 3.0);
  EXPECT_EQ(j1.where.line, 8);
  EXPECT_EQ(j1.where.column, 3);
  // Continuous: no position limits; velocity 0 means "not given": no speed limit.
  const UrdfJoint& j2 = model.joints[1];
  EXPECT_EQ(j2.type, UrdfJointType::kContinuous);
  EXPECT_EQ(j2.lower, -kInf);
  EXPECT_EQ(j2.upper, kInf);
  EXPECT_EQ(j2.max_speed, kInf);
  EXPECT_EQ(j2.axis, Eigen::Vector3d(1, 0, 0));  // the URDF default axis
  // Prismatic with the specification's default lower bound 0.
  const UrdfJoint& j3 = model.joints[2];
  EXPECT_EQ(j3.type, UrdfJointType::kPrismatic);
  EXPECT_EQ(j3.lower, 0.0);
  EXPECT_EQ(j3.upper, 0.5);
  EXPECT_NEAR((j3.axis - Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)).norm(), 0.0, 1e-16);
  EXPECT_EQ(model.joints[3].type, UrdfJointType::kFixed);
  // The tree: a is the root, each link the child of the joint before it.
  EXPECT_EQ(model.root_link, 0);
  EXPECT_EQ(model.links[0].parent_joint, -1);
  EXPECT_EQ(model.links[4].parent_joint, 3);
  EXPECT_EQ(model.links[2].child_joints, std::vector<int>{2});
  EXPECT_EQ(model.find_joint("j3"), 2);
  EXPECT_EQ(model.find_link("zz"), std::nullopt);
}

TEST_F(UrdfReader, RpyIsRollAboutXThenPitchAboutYThenYawAboutZOfTheParentFrame) {
  const auto file = write("r.urdf", robot(R"(  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="fixed">
    <parent link="a"/> <child link="b"/>
    <origin rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="b"/> <child link="c"/>
    <origin rpy="0.1 0.2 0.3"/>
  </joint>
)"));
  const UrdfModel model = read_urdf(file);
  // Pitch +90 deg about y turns x into -z and z into +x.
  const Eigen::Matrix3d R1 = model.joints[0].X_PJ.linear();
  EXPECT_NEAR((R1.col(0) - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((R1.col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  // R = Rz(yaw) Ry(pitch) Rx(roll), written out element by element (the URDF specification's
  // fixed-axis convention).
  const double cr = std::cos(0.1), sr = std::sin(0.1), cp = std::cos(0.2), sp = std::sin(0.2),
               cy = std::cos(0.3), sy = std::sin(0.3);
  Eigen::Matrix3d expected;
  expected << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,          //
      -sp, cp * sr, cp * cr;
  EXPECT_NEAR((model.joints[1].X_PJ.linear() - expected).cwiseAbs().maxCoeff(), 0.0, 1e-15);
}

TEST_F(UrdfReader, ReadsVisualAndCollisionShapes) {
  write("meshes/part.stl", "solid x\nendsolid x\n");
  const auto file =
      write("r.urdf", robot(R"(  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="a">
    <visual name="v0">
      <origin xyz="1 2 3" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="meshes/part.stl" scale="0.001 0.001 0.002"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <geometry><box size="0.1 0.2 0.3"/></geometry>
      <material name="red"><color rgba="1 0 0 0.5"/></material>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.1"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
    <inertial><mass value="3"/></inertial>
  </link>
)"));
  const UrdfModel model = read_urdf(file);
  const UrdfLink& a = model.links.at(0);
  ASSERT_EQ(a.visuals.size(), 2u);
  ASSERT_EQ(a.collisions.size(), 2u);
  const UrdfShape& v0 = a.visuals[0];
  EXPECT_EQ(v0.name, "v0");
  EXPECT_EQ(v0.geometry.type, UrdfGeometryType::kMesh);
  EXPECT_EQ(v0.geometry.mesh_filename, "meshes/part.stl");
  EXPECT_EQ(v0.geometry.mesh_path, std::filesystem::absolute(dir_ / "meshes/part.stl"));
  EXPECT_EQ(v0.geometry.mesh_scale, Eigen::Vector3d(0.001, 0.001, 0.002));
  EXPECT_EQ(v0.X_LG.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR((v0.X_LG.linear().col(0) - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(v0.material, "grey");  // colour from the robot-level material
  ASSERT_TRUE(v0.rgba.has_value());
  EXPECT_EQ(*v0.rgba, Eigen::Vector4d(0.5, 0.5, 0.5, 1));
  EXPECT_EQ(a.visuals[1].geometry.type, UrdfGeometryType::kBox);
  EXPECT_EQ(a.visuals[1].geometry.box_size_m, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(*a.visuals[1].rgba, Eigen::Vector4d(1, 0, 0, 0.5));  // inline colour
  EXPECT_EQ(a.collisions[0].geometry.type, UrdfGeometryType::kCylinder);
  EXPECT_EQ(a.collisions[0].geometry.radius_m, 0.05);
  EXPECT_EQ(a.collisions[0].geometry.length_m, 0.4);
  EXPECT_EQ(a.collisions[1].geometry.type, UrdfGeometryType::kSphere);
  EXPECT_EQ(a.collisions[1].geometry.radius_m, 0.07);
  EXPECT_EQ(a.collisions[1].X_LG.translation(), Eigen::Vector3d(0, 0, -0.1));
  EXPECT_FALSE(a.collisions[1].rgba.has_value());
}

TEST_F(UrdfReader, ReadsMimic) {
  const auto file = write("r.urdf", robot(R"(  <link name="a"/> <link name="b"/> <link name="c"/>
  <joint name="lead" type="revolute">
    <parent link="a"/> <child link="b"/> <limit lower="-1" upper="1" velocity="1"/>
  </joint>
  <joint name="follow" type="continuous">
    <parent link="a"/> <child link="c"/>
    <mimic joint="lead" multiplier="-0.5" offset="0.25"/>
  </joint>
)"));
  const UrdfModel model = read_urdf(file);
  ASSERT_TRUE(model.joints[1].mimic.has_value());
  EXPECT_EQ(model.joints[1].mimic->joint_index, 0);
  EXPECT_EQ(model.joints[1].mimic->multiplier, -0.5);
  EXPECT_EQ(model.joints[1].mimic->offset, 0.25);
  EXPECT_EQ(model.links[0].child_joints, (std::vector<int>{0, 1}));
}

TEST_F(UrdfReader, MalformedXmlNamesLineAndColumnOfTheUnclosedElement) {
  // Line 5: <joint ...> is closed by </link>.
  const std::string text = robot(R"(  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/>
  </link>
)");
  const auto file = write("bad.urdf", text);
  const UrdfError e = urdf_error([&] { (void)read_urdf(file); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.column(), 3);
  EXPECT_EQ(std::string(e.what()), file.string() +
                                       ":5:3: malformed XML: element <joint> is closed by an end "
                                       "tag of another name");
}

TEST_F(UrdfReader, MalformedAttributeAndUnclosedRootAreSyntaxErrors) {
  const UrdfError attribute = urdf_error([&] {
    (void)parse_urdf("<robot>\n  <link name=\"a\"/>  <link name=b/>\n</robot>\n", dir_ / "x.urdf");
  });
  EXPECT_EQ(attribute.line(), 2);
  EXPECT_EQ(attribute.column(), 3);  // tinyxml2 names the first <link> of the line
  EXPECT_NE(attribute.message().find("malformed attribute"), std::string::npos);
  const UrdfError unclosed =
      urdf_error([&] { (void)parse_urdf("<robot>\n  <link name=\"a\"/>\n", dir_ / "x.urdf"); });
  EXPECT_EQ(unclosed.line(), 1);
  EXPECT_EQ(unclosed.column(), 1);
  EXPECT_NE(unclosed.message().find("<robot> is not closed"), std::string::npos);
  const UrdfError empty = urdf_error([&] { (void)parse_urdf("", dir_ / "x.urdf"); });
  EXPECT_NE(empty.message().find("empty"), std::string::npos);
}

TEST_F(UrdfReader, PositionsTellApartElementsOnOneLine) {
  // The second <link name="a"> starts at column 20 of line 4, its name at 26: the duplicate is
  // reported there.
  const UrdfError e = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"b\"/>\n  <link name=\"a\"/> <link name=\"a\"/>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 26);
  EXPECT_EQ(e.key_path(), "link[a].name");
  EXPECT_NE(e.message().find("used twice (first at line 4)"), std::string::npos);
}

TEST_F(UrdfReader, LinkWithTwoParentsIsALoop) {
  const std::string body = R"(  <link name="a"/> <link name="b"/> <link name="c"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="ca" type="fixed"><parent link="a"/>
    <child link="c"/></joint>
)";
  const UrdfError e = urdf_error([&] { (void)parse_urdf(robot(body), dir_ / "x.urdf"); });
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.column(), 12);  // link= of <child link="c"/>
  EXPECT_EQ(e.key_path(), "joint[ca].child.link");
  EXPECT_NE(e.message().find("already has the parent joint 'bc' (line 5)"), std::string::npos);
  EXPECT_NE(e.message().find("closed loop"), std::string::npos);
}

TEST_F(UrdfReader, CycleOfJointsIsALoop) {
  const std::string body = R"(  <link name="root"/> <link name="a"/> <link name="b"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>
)";
  const UrdfError e = urdf_error([&] { (void)parse_urdf(robot(body), dir_ / "x.urdf"); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key_path(), "joint[ba].child.link");
  EXPECT_NE(e.message().find("the joints form a loop (b -> a -> b)"), std::string::npos)
      << e.message();
}

TEST_F(UrdfReader, MissingMeshFileIsReportedAtItsFilename) {
  const auto file = write("r.urdf", robot(R"(  <link name="a">
    <collision>
      <geometry>
        <mesh filename="collision/nothere.stl"/>
      </geometry>
    </collision>
  </link>
)"));
  const UrdfError e = urdf_error([&] { (void)read_urdf(file); });
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.column(), 15);
  EXPECT_EQ(e.key_path(), "link[a].collision[0].geometry.mesh.filename");
  EXPECT_NE(e.message().find("mesh file 'collision/nothere.stl' not found"), std::string::npos);
  EXPECT_NE(e.message().find((dir_ / "collision/nothere.stl").string()), std::string::npos);
}

TEST_F(UrdfReader, PackageUrlsAndDirectoriesAreNotMeshFiles) {
  std::filesystem::create_directories(dir_ / "meshes");
  const UrdfError package = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"><visual><geometry>\n"
                           "    <mesh filename=\"package://kuka/meshes/a.stl\"/>"
                           "</geometry></visual></link>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(package.line(), 4);
  EXPECT_NE(package.message().find("package:// paths need ROS"), std::string::npos);
  const UrdfError directory = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"><visual><geometry><mesh filename=\"meshes\"/>"
                           "</geometry></visual></link>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_NE(directory.message().find("is not a regular file"), std::string::npos);
}

TEST_F(UrdfReader, UnknownJointTypeSuggestsTheClosest) {
  const UrdfError e = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"/> <link name=\"b\"/>\n"
                           "  <joint name=\"j\" type=\"revolut\"><parent link=\"a\"/>"
                           "<child link=\"b\"/></joint>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 19);
  EXPECT_EQ(e.key_path(), "joint[j].type");
  EXPECT_EQ(e.message(),
            "unknown joint type 'revolut'; expected revolute, continuous, prismatic or fixed "
            "(did you mean 'revolute'?)");
  const UrdfError floating = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"/> <link name=\"b\"/>\n"
                           "  <joint name=\"j\" type=\"floating\"><parent link=\"a\"/>"
                           "<child link=\"b\"/></joint>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_NE(floating.message().find("'floating' joints are not supported"), std::string::npos);
}

TEST_F(UrdfReader, MissingLinkAndJointReferences) {
  const UrdfError link = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"link_1\"/> <link name=\"link_2\"/>\n"
                           "  <joint name=\"j\" type=\"fixed\"><parent link=\"lnk_1\"/>"
                           "<child link=\"link_2\"/></joint>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(link.line(), 4);
  EXPECT_EQ(link.column(), 40);
  EXPECT_EQ(link.key_path(), "joint[j].parent.link");
  EXPECT_EQ(link.message(), "no link 'lnk_1' in this URDF (did you mean 'link_1'?)");
  const UrdfError mimic = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"/> <link name=\"b\"/>\n"
                           "  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
                           "<child link=\"b\"/>\n    <mimic joint=\"k\"/></joint>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(mimic.line(), 5);
  EXPECT_EQ(mimic.column(), 12);
  EXPECT_EQ(mimic.key_path(), "joint[j].mimic.joint");
  EXPECT_EQ(mimic.message(), "no joint 'k' in this URDF");
  const UrdfError missing_child = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"/>\n  <joint name=\"j\" type=\"fixed\">"
                           "<parent link=\"a\"/></joint>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(missing_child.key_path(), "joint[j]");
  EXPECT_NE(missing_child.message().find("needs a <child link"), std::string::npos);
}

TEST_F(UrdfReader, NumbersMustBeFiniteAndComplete) {
  const auto origin_error = [&](const std::string& origin) {
    return urdf_error([&] {
      (void)parse_urdf(robot("  <link name=\"a\"/> <link name=\"b\"/>\n"
                             "  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/>"
                             "<child link=\"b\"/>\n    <origin " +
                             origin + "/></joint>\n"),
                       dir_ / "x.urdf");
    });
  };
  const UrdfError nan = origin_error("xyz=\"0 nan 0\"");
  EXPECT_EQ(nan.line(), 5);
  EXPECT_EQ(nan.column(), 13);
  EXPECT_EQ(nan.key_path(), "joint[j].origin.xyz");
  EXPECT_EQ(nan.message(), "'nan' is not a finite number");
  EXPECT_EQ(origin_error("xyz=\"0 1e999 0\"").message(), "'1e999' is not a number");
  EXPECT_EQ(origin_error("rpy=\"0 0\"").message(), "expected 3 numbers, got '0 0'");
  EXPECT_EQ(origin_error("rpy=\"0 0 x\"").message(), "'x' is not a number");
  EXPECT_NE(origin_error("rpy=\"0 0 ${pi}\"").message().find("xacro expression"),
            std::string::npos);
}

TEST_F(UrdfReader, BadLimitsAxesAndShapes) {
  const auto joint_error = [&](const std::string& inside, const std::string& type) {
    return urdf_error([&] {
      (void)parse_urdf(
          robot("  <link name=\"a\"/> <link name=\"b\"/>\n  <joint name=\"j\" type=\"" + type +
                "\"><parent link=\"a\"/><child link=\"b\"/>" + inside + "</joint>\n"),
          dir_ / "x.urdf");
    });
  };
  EXPECT_NE(joint_error("", "revolute").message().find("needs <limit"), std::string::npos);
  EXPECT_EQ(joint_error("<limit lower=\"1\" upper=\"0\" velocity=\"1\"/>", "revolute").message(),
            "the upper limit is below the lower limit");
  EXPECT_EQ(joint_error("<limit lower=\"0\" upper=\"1\" velocity=\"-1\"/>", "prismatic").message(),
            "must not be negative");
  EXPECT_EQ(joint_error("<axis xyz=\"0 0 0\"/>", "continuous").message(),
            "the axis must not be zero");
  const UrdfError shape = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"><collision><geometry><capsule radius=\"1\" "
                           "length=\"2\"/></geometry></collision></link>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(shape.key_path(), "link[a].collision[0].geometry.capsule");
  EXPECT_NE(shape.message().find("unknown geometry <capsule>"), std::string::npos);
  const UrdfError radius = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"><collision><geometry><sphere radius=\"0\"/>"
                           "</geometry></collision></link>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(radius.key_path(), "link[a].collision[0].geometry.sphere.radius");
  EXPECT_EQ(radius.message(), "must be positive");
}

TEST_F(UrdfReader, StructureMustBeOneRobotTree) {
  const UrdfError stray = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"/> <link name=\"b\"/> <link name=\"c\"/>\n"
                           "  <link name=\"x\"/>\n"
                           "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child "
                           "link=\"b\"/></joint>\n"
                           "  <joint name=\"bc\" type=\"fixed\"><parent link=\"b\"/><child "
                           "link=\"c\"/></joint>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(stray.line(), 4);
  EXPECT_EQ(stray.column(), 3);
  EXPECT_NE(stray.message().find("link 'x' is not connected to the tree of 'a'"),
            std::string::npos);
  EXPECT_NE(urdf_error([&] { (void)parse_urdf("<model/>", dir_ / "x.urdf"); })
                .message()
                .find("the root element must be <robot>"),
            std::string::npos);
  EXPECT_NE(urdf_error([&] { (void)parse_urdf("<robot/>", dir_ / "x.urdf"); })
                .message()
                .find("at least one <link>"),
            std::string::npos);
  EXPECT_NE(urdf_error([&] {
              (void)parse_urdf("<robot><link name=\"a\"/></robot>\n<robot/>", dir_ / "x.urdf");
            })
                .message()
                .find("second top-level element"),
            std::string::npos);
  EXPECT_NE(urdf_error([&] {
              (void)parse_urdf(robot("  <xacro:include filename=\"x.xacro\"/>\n"), dir_ / "x.urdf");
            })
                .message()
                .find("expand the xacro"),
            std::string::npos);
}

TEST_F(UrdfReader, NulBytesAndXacroMeshPathsAreRejected) {
  // tinyxml2 would stop at the NUL as if the file ended there.
  const std::string text = robot("  <link name=\"a\"/>\n") + std::string(1, '\0') + "junk";
  const UrdfError nul = urdf_error([&] { (void)parse_urdf(text, dir_ / "x.urdf"); });
  EXPECT_EQ(nul.line(), 5);
  EXPECT_EQ(nul.column(), 1);
  EXPECT_EQ(nul.message(), "the file contains a NUL byte: not a text file");
  const UrdfError xacro = urdf_error([&] {
    (void)parse_urdf(robot("  <link name=\"a\"><visual><geometry><mesh filename=\"$(find "
                           "kuka)/a.stl\"/></geometry></visual></link>\n"),
                     dir_ / "x.urdf");
  });
  EXPECT_EQ(xacro.key_path(), "link[a].visual[0].geometry.mesh.filename");
  EXPECT_NE(xacro.message().find("is a xacro expression"), std::string::npos);
}

TEST_F(UrdfReader, OnlyBoundedRegularFilesAreRead) {
  const UrdfError missing = urdf_error([&] { (void)read_urdf(dir_ / "none.urdf"); });
  EXPECT_EQ(std::string(missing.what()), (dir_ / "none.urdf").string() + ": no such file");
  EXPECT_EQ(missing.line(), 0);
  const UrdfError directory = urdf_error([&] { (void)read_urdf(dir_); });
  EXPECT_NE(directory.message().find("is a directory"), std::string::npos);
  // A FIFO would block a plain open until a writer comes; the reader refuses it at once.
  ASSERT_EQ(mkfifo((dir_ / "fifo.urdf").c_str(), 0600), 0);
  const UrdfError fifo = urdf_error([&] { (void)read_urdf(dir_ / "fifo.urdf"); });
  EXPECT_NE(fifo.message().find("not a regular file"), std::string::npos);
  const auto big = write("big.urdf", robot("  <link name=\"a\"/>\n"));
  UrdfReadOptions small;
  small.max_bytes = 40;
  const UrdfError too_big = urdf_error([&] { (void)read_urdf(big, small); });
  EXPECT_NE(too_big.message().find("more than the limit of 40"), std::string::npos);
  EXPECT_EQ(read_urdf(big).links.size(), 1u);
}

}  // namespace
}  // namespace wiresim

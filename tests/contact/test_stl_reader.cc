#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "contact/mesh_shapes.h"
#include "contact/stl_reader.h"
#include "contact/triangle_mesh.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;
namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class StlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("wiresim_stl_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_text(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  static std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  // read_stl must throw std::runtime_error naming the file and the problem.
  static void expect_error(const fs::path& path, const std::string& problem) {
    try {
      (void)read_stl(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path.string()), std::string::npos) << message;
      EXPECT_NE(message.find(problem), std::string::npos) << message;
    }
  }

  fs::path dir_;
};

void expect_same_triangles(const IndexedMesh& a, const IndexedMesh& b, double tol) {
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.vertices.size(), b.vertices.size());  // welded back to shared vertices
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_LE((a.vertices[a.triangles[t][c]] - b.vertices[b.triangles[t][c]]).norm(), tol);
    }
  }
}

const std::string kFacet =
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
    "      vertex 0 1 0\n    endloop\n  endfacet\n";

TEST_F(StlTest, AsciiRoundTripIsExact) {
  const IndexedMesh mesh =
      make_cylinder_mesh(Vector3d(0.1, 0.2, 0.3), Vector3d(0.4, -0.2, 1.1), 0.25, 16);
  const fs::path path = dir_ / "cylinder_ascii.stl";
  write_stl_ascii(path, mesh);
  expect_same_triangles(mesh, read_stl(path), 0.0);
}

TEST_F(StlTest, BinaryRoundTripToFloatPrecision) {
  const IndexedMesh mesh =
      make_cylinder_mesh(Vector3d(0.1, 0.2, 0.3), Vector3d(0.4, -0.2, 1.1), 0.25, 16);
  const fs::path path = dir_ / "cylinder_binary.stl";
  write_stl_binary(path, mesh);
  EXPECT_EQ(fs::file_size(path), 84U + 50U * mesh.triangles.size());
  expect_same_triangles(mesh, read_stl(path), 1e-7);
}

TEST_F(StlTest, BinaryBeginningWithSolidIsStillBinary) {
  const IndexedMesh mesh = make_box_mesh(Vector3d(0.5, 0.25, 0.125));  // floats exactly
  const fs::path path = dir_ / "solid_header.stl";
  write_stl_binary(path, mesh);
  std::string bytes = read_all(path);
  bytes.replace(0, 11, "solid cube ");
  write_text("solid_header.stl", bytes);
  expect_same_triangles(mesh, read_stl(path), 0.0);
}

TEST_F(StlTest, AsciiDialects) {
  // CRLF line ends, '+' signs, exponents, a named solid and two solids in one file.
  const std::string crlf =
      "solid part one\r\n facet normal 0 0 +1\r\n  outer loop\r\n   vertex 0 0 0\r\n"
      "   vertex 1.0E+00 0 0\r\n   vertex 0 1e0 0\r\n  endloop\r\n endfacet\r\nendsolid part "
      "one\r\n"
      "solid two\n" +
      kFacet + "endsolid two\n";
  const IndexedMesh mesh = read_stl(write_text("dialects.stl", crlf));
  EXPECT_EQ(mesh.triangles.size(), 2U);
  EXPECT_EQ(mesh.vertices.size(), 3U);  // the second facet repeats the first: welded
}

TEST_F(StlTest, ReadMeshGivesAWorkingSolid) {
  const fs::path path = dir_ / "post.stl";
  write_stl_binary(path, make_cylinder_mesh(Vector3d::Zero(), Vector3d::UnitZ(), 0.25, 32));
  const TriangleMesh post(read_stl(path));
  EXPECT_LT(post.project(Vector3d(0.0, 0.05, 0.5)).signed_distance, -0.19);  // inside
  EXPECT_NEAR(post.project(Vector3d(0.0, 0.0, 1.5)).signed_distance, 0.5, 1e-7);
}

TEST_F(StlTest, TruncatedBinary) {
  const fs::path path = dir_ / "truncated.stl";
  write_stl_binary(path, make_box_mesh(Vector3d::Ones()));
  const std::string bytes = read_all(path);
  write_text("truncated.stl", bytes.substr(0, bytes.size() - 10));
  expect_error(path, "truncated");
}

TEST_F(StlTest, BadAsciiTokenNamesTheLine) {
  const std::string text = "solid bad\n" + kFacet +
                           "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n"
                           "      vertex 1 x2 0\n";
  expect_error(write_text("bad_token.stl", text), "line 12: expected a number, found 'x2'");
  expect_error(write_text("bad_keyword.stl", "solid k\n facet normal 0 0 1\n outer lop\n"),
               "expected 'loop', found 'lop'");
  expect_error(write_text("unterminated.stl", "solid k\n" + kFacet), "unexpected end of file");
}

TEST_F(StlTest, NonFiniteCoordinates) {
  std::string text = "solid nan\n" + kFacet + "endsolid nan\n";
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 nan 0");
  expect_error(write_text("nan.stl", text), "non-finite");
  // Binary: an infinite float in the first corner.
  const fs::path path = dir_ / "inf.stl";
  write_stl_binary(path, make_box_mesh(Vector3d::Ones()));
  std::string bytes = read_all(path);
  const char inf_le[4] = {0x00, 0x00, static_cast<char>(0x80), 0x7f};
  bytes.replace(84 + 12, 4, inf_le, 4);
  write_text("inf.stl", bytes);
  expect_error(path, "non-finite");
}

// A binary STL holds floats; an ASCII coordinate beyond their range made the squared distances
// of TriangleMesh overflow to infinity (a fuzz finding: non-finite projections).
TEST_F(StlTest, AsciiCoordinatesBeyondTheFloatRange) {
  std::string text = "solid big\n" + kFacet + "endsolid big\n";
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1e300 0 0");
  expect_error(write_text("big.stl", text), "line 5: vertex coordinate beyond the range");
  // The largest float itself is still a coordinate.
  text.replace(text.find("1e300"), 5, "3.4028234663852886e38");
  EXPECT_EQ(read_stl(write_text("largest.stl", text)).vertices[1].x(), 3.4028234663852886e38);
}

TEST_F(StlTest, ZeroFacetsEmptyAndMissingFiles) {
  expect_error(write_text("empty_solid.stl", "solid nothing\nendsolid nothing\n"), "zero facets");
  expect_error(write_text("zero_binary.stl", std::string(84, '\0')), "zero facets");
  expect_error(write_text("empty.stl", ""), "empty");
  expect_error(write_text("garbage.stl", "not an stl"), "not ASCII");
  expect_error(dir_ / "missing.stl", "cannot open");
}

// A job may name a FIFO or a device as its mesh: refused at once, not read forever.
TEST_F(StlTest, OnlyRegularFilesAreRead) {
  const fs::path fifo = dir_ / "pipe.stl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_error(fifo, "it is a FIFO (named pipe), not a regular file");
  try {
    (void)read_stl("/dev/zero");
    ADD_FAILURE() << "no error for /dev/zero";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("it is a character device, not a regular file"),
              std::string::npos)
        << e.what();
  }
  expect_error(dir_, "it is a directory");
}

TEST_F(StlTest, SizeAndFacetLimits) {
  const fs::path binary = dir_ / "box.stl";
  write_stl_binary(binary, make_box_mesh(Vector3d::Ones()));  // 12 facets, 684 bytes
  StlLimits limits;
  limits.max_facets = 11;
  try {
    (void)read_stl_file(binary, 0.0, limits);
    ADD_FAILURE() << "more facets than the limit were read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("binary STL with 12 facets, more than the 11"),
              std::string::npos)
        << e.what();
  }
  limits.max_facets = 1;
  const fs::path ascii = write_text("two.stl", "solid t\n" + kFacet + kFacet + "endsolid t\n");
  try {
    (void)read_stl_file(ascii, 0.0, limits);
    ADD_FAILURE() << "more facets than the limit were read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 9: more than 1 facets"), std::string::npos)
        << e.what();
  }
  limits = StlLimits{};
  limits.max_bytes = 683;
  try {
    (void)read_stl_file(binary, 0.0, limits);
    ADD_FAILURE() << "a file above the size limit was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("it is 684 bytes, more than the 683 bytes"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_stl_file(binary).facets, 12u);
}

TEST_F(StlTest, FacetsCountsWhatWeldingDrops) {
  // The second facet has two equal corners: welded away, still counted as read.
  std::string text = "solid w\n" + kFacet + kFacet + "endsolid w\n";
  text.replace(text.rfind("vertex 1 0 0"), 12, "vertex 0 0 0");
  const StlFile stl = read_stl_file(write_text("weld.stl", text));
  EXPECT_EQ(stl.facets, 2u);
  EXPECT_EQ(stl.mesh.triangles.size(), 1u);
}

TEST_F(StlTest, MessagesQuoteShortExcerpts) {
  const std::string huge(5'000'000, 'q');
  const std::string text =
      "solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 " + huge + " 0\n";
  try {
    (void)read_stl(write_text("huge.stl", text));
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("expected a number, found '" + std::string(40, 'q') + "...'"),
              std::string::npos);
    EXPECT_LT(message.size(), 300u);
  }
  std::string nul = "solid x\n" + kFacet + "endsolid x\n";
  nul.replace(nul.find("endloop"), 7, std::string("end\0loop", 8));
  expect_error(write_text("nul.stl", nul), "expected 'endloop', found 'end\\0loop'");
}

TEST_F(StlTest, SubnormalCoordinateIsRejected) {
  std::string text = "solid s\n" + kFacet + "endsolid s\n";
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 4.9e-324 0");
  expect_error(write_text("subnormal.stl", text), "coordinate '4.9e-324' is subnormal");
}

}  // namespace
}  // namespace wiresim

#include "contact/stl_reader.h"

#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "contact/untrusted_file.h"

namespace wiresim {
namespace {

using Eigen::Vector3d;

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kFacetBytes = 50;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem) {
  throw std::runtime_error("STL file '" + path.string() + "': " + problem);
}

std::uint32_t read_u32_le(const unsigned char* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8) |
         (static_cast<std::uint32_t>(bytes[2]) << 16) |
         (static_cast<std::uint32_t>(bytes[3]) << 24);
}

void write_u32_le(std::uint32_t value, std::array<char, 4>& out) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((value >> (8 * i)) & 0xffU);
}

std::vector<Vector3d> parse_binary(const std::filesystem::path& path, const std::string& data,
                                   std::uint32_t facets) {
  std::vector<Vector3d> corners;
  corners.reserve(3 * static_cast<std::size_t>(facets));
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  for (std::size_t f = 0; f < facets; ++f) {
    // Skip the 12-byte normal; the corners follow, then a 2-byte attribute count.
    const unsigned char* facet = bytes + kHeaderBytes + 4 + f * kFacetBytes + 12;
    for (int c = 0; c < 3; ++c) {
      Vector3d p;
      for (int i = 0; i < 3; ++i) {
        p[i] = static_cast<double>(std::bit_cast<float>(read_u32_le(facet + 4 * (3 * c + i))));
      }
      if (!p.allFinite()) {
        fail(path, "binary facet " + std::to_string(f) + " has a non-finite coordinate");
      }
      corners.push_back(p);
    }
  }
  return corners;
}

// Whitespace-separated tokens with the line each starts on, for error messages.
class Tokenizer {
 public:
  explicit Tokenizer(std::string_view text) : text_(text) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string_view next() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  [[nodiscard]] int line() const { return line_; }

 private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

class AsciiParser {
 public:
  AsciiParser(const std::filesystem::path& path, std::string_view text, std::size_t max_facets)
      : path_(path), tokens_(text), max_facets_(max_facets) {}

  std::vector<Vector3d> parse() {
    expect("solid");
    tokens_.skip_line();  // the solid's name, if any
    for (;;) {
      if (tokens_.at_end()) error("unexpected end of file, expected 'facet' or 'endsolid'");
      const std::string_view word = tokens_.next();
      if (word == "facet") {
        if (corners_.size() / 3 >= max_facets_) {
          error("more than " + std::to_string(max_facets_) + " facets, the most a mesh may have");
        }
        parse_facet();
      } else if (word == "endsolid") {
        tokens_.skip_line();
        if (tokens_.at_end()) break;
        expect("solid");  // several solids in one file
        tokens_.skip_line();
      } else {
        error("expected 'facet' or 'endsolid', found '" + excerpt(word) + "'");
      }
    }
    return std::move(corners_);
  }

 private:
  void parse_facet() {
    expect("normal");
    (void)number();  // checked for syntax, recomputed from the vertex order
    (void)number();
    (void)number();
    expect("outer");
    expect("loop");
    for (int c = 0; c < 3; ++c) {
      expect("vertex");
      Vector3d p;
      for (int i = 0; i < 3; ++i) p[i] = number();
      if (!p.allFinite()) error("non-finite vertex coordinate");
      // What a binary STL can hold; beyond it, squared distances between corners overflow.
      if ((p.array().abs() > std::numeric_limits<float>::max()).any()) {
        error("vertex coordinate beyond the range of STL's 32-bit floats");
      }
      corners_.push_back(p);
    }
    expect("endloop");
    expect("endfacet");
  }

  void expect(std::string_view keyword) {
    if (tokens_.at_end()) error("unexpected end of file, expected '" + std::string(keyword) + "'");
    const std::string_view word = tokens_.next();
    if (word != keyword) {
      error("expected '" + std::string(keyword) + "', found '" + excerpt(word) + "'");
    }
  }

  double number() {
    if (tokens_.at_end()) error("unexpected end of file, expected a number");
    std::string_view word = tokens_.next();
    const std::string_view original = word;
    if (!word.empty() && word.front() == '+') word.remove_prefix(1);  // from_chars rejects '+'
    double value = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size()) {
      error("expected a number, found '" + excerpt(original) + "'");
    }
    // A subnormal coordinate is no geometry; its products would lose all precision.
    if (value != 0.0 && std::abs(value) < std::numeric_limits<double>::min()) {
      error("coordinate '" + excerpt(original) + "' is subnormal (too close to zero); write 0");
    }
    return value;
  }

  [[noreturn]] void error(const std::string& problem) const {
    fail(path_, "line " + std::to_string(tokens_.line()) + ": " + problem);
  }

  const std::filesystem::path& path_;
  Tokenizer tokens_;
  std::size_t max_facets_;
  std::vector<Vector3d> corners_;
};

bool starts_with_solid(const std::string& data) {
  std::size_t i = 0;
  while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
  return data.compare(i, 5, "solid") == 0;
}

Vector3d unit_normal(const IndexedMesh& mesh, const Eigen::Vector3i& t) {
  const Vector3d n =
      (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
  const double length = n.norm();
  return length > 0.0 ? Vector3d(n / length) : Vector3d::Zero();
}

void check_indices(const std::filesystem::path& path, const IndexedMesh& mesh) {
  const auto n = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) fail(path, "vertex index out of range");
  }
}

}  // namespace

StlFile read_stl_file(const std::filesystem::path& path, double weld_tolerance,
                      const StlLimits& limits) {
  std::string data;
  try {
    data = read_regular_file(path, limits.max_bytes);
  } catch (const std::runtime_error& e) {
    fail(path, e.what());
  }
  if (data.empty()) fail(path, "file is empty");

  std::vector<Vector3d> corners;
  bool binary = false;
  std::uint32_t declared = 0;
  if (data.size() >= kHeaderBytes + 4) {
    declared = read_u32_le(reinterpret_cast<const unsigned char*>(data.data()) + kHeaderBytes);
    binary = data.size() == kHeaderBytes + 4 + kFacetBytes * static_cast<std::size_t>(declared);
  }
  if (binary) {
    if (declared == 0) fail(path, "binary STL with zero facets");
    if (declared > limits.max_facets) {
      fail(path, "binary STL with " + std::to_string(declared) + " facets, more than the " +
                     std::to_string(limits.max_facets) + " a mesh may have");
    }
    corners = parse_binary(path, data, declared);
  } else if (starts_with_solid(data)) {
    corners = AsciiParser(path, data, limits.max_facets).parse();
    if (corners.empty()) fail(path, "ASCII STL with zero facets");
  } else if (data.size() < kHeaderBytes + 4) {
    fail(path, "too short for a binary STL (" + std::to_string(data.size()) +
                   " bytes) and not ASCII (does not begin with 'solid')");
  } else {
    fail(path, "binary STL header declares " + std::to_string(declared) + " facets (" +
                   std::to_string(kHeaderBytes + 4 + kFacetBytes * std::size_t{declared}) +
                   " bytes) but the file has " + std::to_string(data.size()) +
                   " bytes: truncated or corrupt");
  }
  StlFile out;
  out.facets = corners.size() / 3;
  out.mesh = weld_vertices(corners, weld_tolerance);
  return out;
}

IndexedMesh read_stl(const std::filesystem::path& path, double weld_tolerance) {
  return read_stl_file(path, weld_tolerance).mesh;
}

void write_stl_ascii(const std::filesystem::path& path, const IndexedMesh& mesh,
                     const std::string& solid_name) {
  check_indices(path, mesh);
  std::ofstream out(path);
  if (!out) fail(path, "cannot open for writing");
  out.precision(17);
  out << "solid " << solid_name << '\n';
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vector3d n = unit_normal(mesh, t);
    out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const Vector3d& p = mesh.vertices[t[c]];
      out << "      vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << solid_name << '\n';
  if (!out) fail(path, "write error");
}

void write_stl_binary(const std::filesystem::path& path, const IndexedMesh& mesh) {
  check_indices(path, mesh);
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot open for writing");
  std::array<char, kHeaderBytes> header{};
  const std::string_view banner = "binary STL written by wiresim";
  std::memcpy(header.data(), banner.data(), banner.size());
  out.write(header.data(), header.size());
  std::array<char, 4> word{};
  write_u32_le(static_cast<std::uint32_t>(mesh.triangles.size()), word);
  out.write(word.data(), word.size());
  const auto put = [&](const Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      write_u32_le(std::bit_cast<std::uint32_t>(static_cast<float>(v[i])), word);
      out.write(word.data(), word.size());
    }
  };
  for (const Eigen::Vector3i& t : mesh.triangles) {
    put(unit_normal(mesh, t));
    for (int c = 0; c < 3; ++c) put(mesh.vertices[t[c]]);
    const std::array<char, 2> attribute{};
    out.write(attribute.data(), attribute.size());
  }
  if (!out) fail(path, "write error");
}

}  // namespace wiresim

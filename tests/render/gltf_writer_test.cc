// The .glb container against the glTF 2.0 specification's layout, and base64 against RFC 4648's
// test vectors.
#include "render/gltf_writer.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace wiresim::render {
namespace {

std::uint32_t u32(const std::string& bytes, size_t at) {
  std::uint32_t x = 0;
  for (int i = 3; i >= 0; --i) x = (x << 8) | static_cast<unsigned char>(bytes[at + i]);
  return x;
}

TEST(GlbBuilder, WritesHeaderChunksAndAlignedAccessorsAsTheSpecificationLaysThemOut) {
  GlbBuilder b;
  const int indices = b.add_indices({0, 1, 2});
  const int positions = b.add_floats({0.f, 1.f, 2.f, -3.f, 4.f, 0.5f, 7.f, 8.f, 9.f}, "VEC3", true);
  EXPECT_EQ(indices, 0);
  EXPECT_EQ(positions, 1);
  const std::string glb = b.glb();
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(u32(glb, 4), 2u);
  EXPECT_EQ(u32(glb, 8), glb.size());
  const std::uint32_t json_length = u32(glb, 12);
  EXPECT_EQ(json_length % 4, 0u);
  EXPECT_EQ(glb.substr(16, 4), "JSON");
  const auto doc = nlohmann::json::parse(glb.substr(20, json_length));
  const std::uint32_t bin_length = u32(glb, 20 + json_length);
  EXPECT_EQ(glb.substr(24 + json_length, 4), std::string("BIN\0", 4));
  EXPECT_EQ(28 + json_length + bin_length, glb.size());
  // 12 bytes of indices, then 36 of floats at offset 12 (already aligned).
  EXPECT_EQ(doc["buffers"][0]["byteLength"], 48);
  EXPECT_EQ(doc["bufferViews"][1]["byteOffset"], 12);
  EXPECT_EQ(doc["accessors"][1]["count"], 3);
  EXPECT_EQ(doc["accessors"][1]["min"], nlohmann::json::parse("[-3, 1, 0.5]"));
  EXPECT_EQ(doc["accessors"][1]["max"], nlohmann::json::parse("[7, 8, 9]"));
  EXPECT_EQ(doc["accessors"][0]["componentType"], 5125);
  float y = 0.f;
  std::memcpy(&y, glb.data() + 28 + json_length + 12 + 4 * 4, 4);
  EXPECT_EQ(y, 4.f);  // the fifth float: little-endian IEEE 754, as the file stores it
}

TEST(GlbBuilder, RefusesValuesThatDoNotFillWholeElements) {
  GlbBuilder b;
  EXPECT_THROW(b.add_floats({1.f, 2.f}, "VEC3"), std::invalid_argument);
  EXPECT_THROW(b.add_floats({1.f}, "MAT4"), std::invalid_argument);
}

TEST(Base64, EncodesTheRfc4648TestVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

}  // namespace
}  // namespace wiresim::render

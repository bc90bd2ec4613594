// A glTF 2.0 binary (.glb) assembled in memory: one buffer, the JSON document beside it. Enough
// of the format for what the viewer draws (triangle and line meshes, nodes, a step animation);
// the caller fills in meshes, nodes and animations in the JSON, this class owns the bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wiresim::render {

class GlbBuilder {
 public:
  GlbBuilder();

  // The document (asset and buffers are set; meshes, nodes, ... are the caller's). Keys keep
  // their insertion order, so the same calls give the same bytes.
  nlohmann::ordered_json& json() { return json_; }

  // Appends values as a bufferView and an accessor of `type` ("SCALAR", "VEC3", "VEC4") and
  // returns the accessor's index. min and max (which glTF requires for POSITION and animation
  // inputs) are written when `bounds`. values.size() must be a multiple of the type's
  // components; throws std::invalid_argument otherwise.
  int add_floats(const std::vector<float>& values, const char* type, bool bounds = false);
  // Triangle or line indices (unsigned 32-bit, target ELEMENT_ARRAY_BUFFER).
  int add_indices(const std::vector<std::uint32_t>& indices);

  // The .glb file: header, JSON chunk (space-padded), BIN chunk (zero-padded).
  [[nodiscard]] std::string glb() const;

 private:
  int add_view(const void* data, size_t bytes, int target);

  nlohmann::ordered_json json_;
  std::string bin_;
};

// RFC 4648 base64 of bytes, for embedding a .glb in a web page.
[[nodiscard]] std::string base64(const std::string& bytes);

}  // namespace wiresim::render

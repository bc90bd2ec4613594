#include "render/gltf_writer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace wiresim::render {
namespace {

constexpr int kFloat = 5126;         // componentType FLOAT
constexpr int kUnsignedInt = 5125;   // componentType UNSIGNED_INT
constexpr int kArrayBuffer = 34962;  // bufferView targets
constexpr int kElementArrayBuffer = 34963;

int components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  throw std::invalid_argument("GlbBuilder: unsupported accessor type " + type);
}

void put_u32(std::string& out, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((x >> (8 * i)) & 0xffu);
}

}  // namespace

GlbBuilder::GlbBuilder() {
  json_["asset"] = {{"version", "2.0"}, {"generator", "wiresim"}};
  json_["bufferViews"] = nlohmann::ordered_json::array();
  json_["accessors"] = nlohmann::ordered_json::array();
}

int GlbBuilder::add_view(const void* data, size_t bytes, int target) {
  bin_.append((4 - bin_.size() % 4) % 4, '\0');  // accessors of 4-byte types align to 4
  nlohmann::ordered_json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
  if (target != 0) view["target"] = target;
  bin_.append(static_cast<const char*>(data), bytes);
  json_["bufferViews"].push_back(std::move(view));
  return static_cast<int>(json_["bufferViews"].size()) - 1;
}

int GlbBuilder::add_floats(const std::vector<float>& values, const char* type, bool bounds) {
  const int n = components(type);
  if (values.size() % static_cast<size_t>(n) != 0) {
    throw std::invalid_argument("GlbBuilder::add_floats: values do not fill whole elements");
  }
  const int view =
      add_view(values.data(), values.size() * sizeof(float), bounds ? kArrayBuffer : 0);
  nlohmann::ordered_json accessor = {{"bufferView", view},
                                     {"componentType", kFloat},
                                     {"count", values.size() / static_cast<size_t>(n)},
                                     {"type", type}};
  if (bounds && !values.empty()) {
    std::vector<float> lo(static_cast<size_t>(n), std::numeric_limits<float>::max());
    std::vector<float> hi(static_cast<size_t>(n), std::numeric_limits<float>::lowest());
    for (size_t i = 0; i < values.size(); ++i) {
      const size_t c = i % static_cast<size_t>(n);
      lo[c] = std::min(lo[c], values[i]);
      hi[c] = std::max(hi[c], values[i]);
    }
    accessor["min"] = lo;
    accessor["max"] = hi;
  }
  json_["accessors"].push_back(std::move(accessor));
  return static_cast<int>(json_["accessors"].size()) - 1;
}

int GlbBuilder::add_indices(const std::vector<std::uint32_t>& indices) {
  const int view =
      add_view(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
  json_["accessors"].push_back({{"bufferView", view},
                                {"componentType", kUnsignedInt},
                                {"count", indices.size()},
                                {"type", "SCALAR"}});
  return static_cast<int>(json_["accessors"].size()) - 1;
}

std::string GlbBuilder::glb() const {
  nlohmann::ordered_json doc = json_;
  doc["buffers"] = {{{"byteLength", bin_.size()}}};
  std::string text = doc.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  std::string bin = bin_;
  bin.append((4 - bin.size() % 4) % 4, '\0');
  std::string out = "glTF";
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  out += "JSON";
  out += text;
  put_u32(out, static_cast<std::uint32_t>(bin.size()));
  out += std::string("BIN\0", 4);
  out += bin;
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(4 * ((bytes.size() + 2) / 3));
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    std::uint32_t group = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16;
    if (n > 1) group |= std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8;
    if (n > 2) group |= static_cast<unsigned char>(bytes[i + 2]);
    out += kDigits[(group >> 18) & 63];
    out += kDigits[(group >> 12) & 63];
    out += n > 1 ? kDigits[(group >> 6) & 63] : '=';
    out += n > 2 ? kDigits[group & 63] : '=';
  }
  return out;
}

}  // namespace wiresim::render

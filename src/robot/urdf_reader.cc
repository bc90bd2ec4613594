#include "robot/urdf_reader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <tinyxml2.h>

#include "robot/bounded_file.h"
#include "robot/closest_name.h"
#include "robot/urdf_tree.h"
#include "robot/xml_positions.h"

namespace wiresim {
namespace {

using tinyxml2::XMLElement;

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// Splits on blanks; the words of an attribute value like "0 0 0.675".
std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_blank(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_blank(text[i])) ++i;
    if (i > start) out.push_back(text.substr(start, i - start));
  }
  return out;
}

std::string in_quotes(std::string_view text) {
  std::string out(1, '\'');
  out.append(text);
  out.push_back('\'');
  return out;
}

// Why the value is not `count` finite numbers, or "" when it is (then `out` holds them).
std::string parse_numbers(std::string_view text, std::size_t count, double* out) {
  if (text.find("${") != std::string_view::npos || text.find("$(") != std::string_view::npos) {
    return in_quotes(text) + " is a xacro expression; expand the xacro into a plain URDF first";
  }
  const std::vector<std::string_view> parts = words(text);
  if (parts.size() != count) {
    return "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
           in_quotes(text);
  }
  for (std::size_t i = 0; i < count; ++i) {
    const std::string_view word = parts[i];
    // from_chars rejects a leading '+', which XML numbers may have.
    const std::string_view digits = word.front() == '+' ? word.substr(1) : word;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size()) {
      return in_quotes(word) + " is not a number";
    }
    if (!std::isfinite(value)) return in_quotes(word) + " is not a finite number";
    out[i] = value;
  }
  return {};
}

// R = Rz(yaw) Ry(pitch) Rx(roll): URDF's fixed-axis roll, pitch, yaw.
Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

class Reader {
 public:
  Reader(std::string_view text, std::filesystem::path file) : text_(text), file_(std::move(file)) {}

  UrdfModel read() {
    tinyxml2::XMLDocument document(true, tinyxml2::COLLAPSE_WHITESPACE);
    // tinyxml2 stops at a NUL byte as if the file ended there; a text file has none.
    if (const std::size_t nul = text_.find('\0'); nul != std::string_view::npos) {
      const std::size_t line_start = text_.rfind('\n', nul);
      const std::size_t column = line_start == std::string_view::npos ? nul : nul - line_start - 1;
      const auto line =
          std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
      fail(UrdfPosition{static_cast<int>(line) + 1, static_cast<int>(column) + 1}, "",
           "the file contains a NUL byte: not a text file");
    }
    document.Parse(text_.data(), text_.size());
    if (document.Error()) syntax_error(document);
    positions_.emplace(text_, document);
    const XMLElement* robot = document.RootElement();
    if (robot == nullptr) fail(UrdfPosition{}, "", "no XML element; a URDF has one <robot>");
    if (std::string_view(robot->Name()) != "robot") {
      fail(robot, std::string(robot->Name()),
           "the root element must be <robot>, got <" + std::string(robot->Name()) + ">");
    }
    if (const XMLElement* second = robot->NextSiblingElement()) {
      fail(second, std::string(second->Name()),
           "a URDF has one <robot> element; this is a second top-level element");
    }
    model_.file = file_;
    if (const char* name = robot->Attribute("name")) model_.name = name;
    std::map<std::string, Eigen::Vector4d> colours;
    for (const XMLElement* e = robot->FirstChildElement("material"); e != nullptr;
         e = e->NextSiblingElement("material")) {
      const std::string name = required(e, "name", "material");
      if (const auto rgba = colour(e, "material[" + name + "]")) colours[name] = *rgba;
    }
    for (const XMLElement* e = robot->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string_view tag = e->Name();
      if (tag.starts_with("xacro:")) {
        fail(e, std::string(tag), "a xacro macro; expand the xacro into a plain URDF first");
      } else if (tag == "link") {
        read_link(e, colours);
      } else if (tag == "joint") {
        read_joint(e);
      }
    }
    if (model_.links.empty()) fail(robot, "robot", "a URDF needs at least one <link>");
    check_names();
    connect_urdf_tree(model_);
    return std::move(model_);
  }

 private:
  [[noreturn]] void fail(UrdfPosition where, const std::string& key_path,
                         const std::string& message) const {
    throw UrdfError(file_, where, key_path, message);
  }
  [[noreturn]] void fail(const XMLElement* e, const std::string& key_path,
                         const std::string& message) const {
    fail(positions_->of(e), key_path, message);
  }
  [[noreturn]] void fail(const XMLElement* e, const char* attribute, const std::string& key_path,
                         const std::string& message) const {
    fail(positions_->of(e, attribute), key_path + "." + attribute, message);
  }

  [[noreturn]] void syntax_error(const tinyxml2::XMLDocument& document) const {
    // tinyxml2 names the element in its error string as "XMLElement name=NAME".
    const std::string detail = document.ErrorStr();
    std::string element;
    if (const std::size_t at = detail.find("XMLElement name="); at != std::string::npos) {
      element = detail.substr(at + 16);
      element = element.substr(0, element.find_first_of(" \t\r\n"));
    }
    // Positions come from the raw text; tinyxml2 reports lines only.
    tinyxml2::XMLDocument empty;
    const XmlPositions lines(text_, empty);
    const UrdfPosition where = lines.of_error(document.ErrorLineNum(), element);
    if (element.empty()) element = lines.tag_at(where);
    const std::string what = element.empty() ? "" : "<" + element + "> ";
    std::string message;
    switch (document.ErrorID()) {
      case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        message = "element " + what + "is closed by an end tag of another name";
        break;
      case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
        message = "malformed attribute in element " + what +
                  "(attributes are name=\"value\", each name once)";
        break;
      case tinyxml2::XML_ERROR_PARSING_ELEMENT:
        message = "malformed element " + what;
        break;
      case tinyxml2::XML_ERROR_PARSING_COMMENT:
        message = "comment is not closed by -->";
        break;
      case tinyxml2::XML_ERROR_PARSING_CDATA:
        message = "CDATA section is not closed by ]]>";
        break;
      case tinyxml2::XML_ERROR_PARSING_DECLARATION:
        message = "malformed <?...?> declaration";
        break;
      case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        message = "the file is empty; a URDF has one <robot> element";
        break;
      case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
        message = "elements nested too deeply";
        break;
      case tinyxml2::XML_ERROR_PARSING:
        message = element.empty() ? "malformed XML"
                                  : "element " + what + "is not closed before the file ends";
        break;
      default:
        message = std::string("malformed XML (") + document.ErrorName() + ")";
        break;
    }
    fail(where, "", "malformed XML: " + message);
  }

  std::string required(const XMLElement* e, const char* attribute, const std::string& key_path) {
    const char* value = e->Attribute(attribute);
    if (value == nullptr || *value == '\0') {
      fail(e, key_path, std::string("needs a non-empty '") + attribute + "' attribute");
    }
    return value;
  }

  // The attribute's `count` numbers, or `fallback` when the attribute is absent.
  template <std::size_t N>
  std::array<double, N> numbers(const XMLElement* e, const char* attribute,
                                const std::string& key_path, std::array<double, N> fallback) {
    const char* value = e->Attribute(attribute);
    if (value == nullptr) return fallback;
    std::array<double, N> out{};
    const std::string why = parse_numbers(value, N, out.data());
    if (!why.empty()) fail(e, attribute, key_path, why);
    return out;
  }
  double number(const XMLElement* e, const char* attribute, const std::string& key_path,
                double fallback) {
    return numbers<1>(e, attribute, key_path, {fallback})[0];
  }
  double positive(const XMLElement* e, const char* attribute, const std::string& key_path) {
    if (e->Attribute(attribute) == nullptr) {
      fail(e, key_path, std::string("needs a '") + attribute + "' attribute");
    }
    const double value = number(e, attribute, key_path, 0.0);
    if (!(value > 0.0)) fail(e, attribute, key_path, "must be positive");
    return value;
  }

  // <origin xyz rpy>, the identity when absent.
  Eigen::Isometry3d origin(const XMLElement* parent, const std::string& key_path) {
    const XMLElement* e = parent->FirstChildElement("origin");
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (e == nullptr) return X;
    const std::string path = key_path + ".origin";
    const auto xyz = numbers<3>(e, "xyz", path, {0, 0, 0});
    const auto rpy = numbers<3>(e, "rpy", path, {0, 0, 0});
    X.linear() = rpy_rotation(rpy[0], rpy[1], rpy[2]);
    X.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    return X;
  }

  // rgba of a <material> element's <color>, if it has one.
  std::optional<Eigen::Vector4d> colour(const XMLElement* material, const std::string& key_path) {
    const XMLElement* c = material->FirstChildElement("color");
    if (c == nullptr) return std::nullopt;
    if (c->Attribute("rgba") == nullptr) fail(c, key_path + ".color", "needs an 'rgba' attribute");
    const auto v = numbers<4>(c, "rgba", key_path + ".color", {0, 0, 0, 0});
    for (const double x : v) {
      if (x < 0.0 || x > 1.0) fail(c, "rgba", key_path + ".color", "components must lie in [0, 1]");
    }
    return Eigen::Vector4d(v[0], v[1], v[2], v[3]);
  }

  std::filesystem::path mesh_file(const XMLElement* mesh, const std::string& filename,
                                  const std::string& key_path) {
    std::string path = filename;
    if (path.find("$(") != std::string::npos || path.find("${") != std::string::npos) {
      fail(
          mesh, "filename", key_path,
          in_quotes(filename) + " is a xacro expression; expand the xacro into a plain URDF first");
    }
    if (path.starts_with("package://")) {
      fail(mesh, "filename", key_path,
           in_quotes(filename) +
               ": package:// paths need ROS to resolve; write the path relative "
               "to this URDF file");
    }
    if (path.starts_with("file://")) path = path.substr(7);
    std::filesystem::path resolved(path);
    if (resolved.is_relative()) resolved = file_.parent_path() / resolved;
    std::error_code ec;
    resolved = std::filesystem::absolute(resolved, ec).lexically_normal();
    const std::filesystem::file_status status = std::filesystem::status(resolved, ec);
    if (!std::filesystem::exists(status)) {
      fail(mesh, "filename", key_path,
           "mesh file " + in_quotes(filename) + " not found (" + resolved.string() + ")");
    }
    if (!std::filesystem::is_regular_file(status)) {
      fail(mesh, "filename", key_path, "mesh " + in_quotes(filename) + " is not a regular file");
    }
    return resolved;
  }

  UrdfGeometry geometry(const XMLElement* shape, const std::string& key_path) {
    const XMLElement* g = shape->FirstChildElement("geometry");
    if (g == nullptr) fail(shape, key_path, "needs a <geometry>");
    const std::string path = key_path + ".geometry";
    const XMLElement* e = g->FirstChildElement();
    if (e == nullptr) fail(g, path, "needs one of <mesh>, <box>, <cylinder>, <sphere>");
    if (const XMLElement* extra = e->NextSiblingElement()) {
      fail(extra, path, "has more than one shape; use one <visual>/<collision> per shape");
    }
    UrdfGeometry out;
    const std::string_view tag = e->Name();
    const std::string shape_path = path + "." + std::string(tag);
    if (tag == "mesh") {
      out.type = UrdfGeometryType::kMesh;
      out.mesh_filename = required(e, "filename", shape_path);
      const auto s = numbers<3>(e, "scale", shape_path, {1, 1, 1});
      for (const double x : s) {
        if (!(x > 0.0)) fail(e, "scale", shape_path, "scale factors must be positive");
      }
      out.mesh_scale = Eigen::Vector3d(s[0], s[1], s[2]);
      out.mesh_path = mesh_file(e, out.mesh_filename, shape_path);
    } else if (tag == "box") {
      out.type = UrdfGeometryType::kBox;
      if (e->Attribute("size") == nullptr) fail(e, shape_path, "needs a 'size' attribute");
      const auto s = numbers<3>(e, "size", shape_path, {0, 0, 0});
      for (const double x : s) {
        if (!(x > 0.0)) fail(e, "size", shape_path, "edge lengths must be positive");
      }
      out.box_size_m = Eigen::Vector3d(s[0], s[1], s[2]);
    } else if (tag == "cylinder") {
      out.type = UrdfGeometryType::kCylinder;
      out.radius_m = positive(e, "radius", shape_path);
      out.length_m = positive(e, "length", shape_path);
    } else if (tag == "sphere") {
      out.type = UrdfGeometryType::kSphere;
      out.radius_m = positive(e, "radius", shape_path);
    } else {
      fail(e, shape_path,
           "unknown geometry <" + std::string(tag) + ">; expected mesh, box, cylinder or sphere");
    }
    return out;
  }

  void read_shapes(const XMLElement* link, const char* tag, const std::string& key_path,
                   const std::map<std::string, Eigen::Vector4d>& colours,
                   std::vector<UrdfShape>& out) {
    const bool visual = std::string_view(tag) == "visual";
    for (const XMLElement* e = link->FirstChildElement(tag); e != nullptr;
         e = e->NextSiblingElement(tag)) {
      const std::string path = key_path + "." + tag + "[" + std::to_string(out.size()) + "]";
      UrdfShape shape;
      if (const char* name = e->Attribute("name")) shape.name = name;
      shape.where = positions_->of(e);
      shape.X_LG = origin(e, path);
      shape.geometry = geometry(e, path);
      if (const XMLElement* m = visual ? e->FirstChildElement("material") : nullptr) {
        if (const char* name = m->Attribute("name")) shape.material = name;
        shape.rgba = colour(m, path + ".material");
        if (!shape.rgba && !shape.material.empty()) {
          if (const auto found = colours.find(shape.material); found != colours.end()) {
            shape.rgba = found->second;
          }
        }
      }
      out.push_back(std::move(shape));
    }
  }

  void read_link(const XMLElement* e, const std::map<std::string, Eigen::Vector4d>& colours) {
    UrdfLink link;
    link.name = required(e, "name", "link");
    link.where = positions_->of(e);
    const std::string path = "link[" + link.name + "]";
    read_shapes(e, "visual", path, colours, link.visuals);
    read_shapes(e, "collision", path, colours, link.collisions);
    link_elements_.push_back(e);
    model_.links.push_back(std::move(link));
  }

  std::string link_reference(const XMLElement* joint, const char* tag, const std::string& key_path,
                             UrdfPosition& where) {
    const XMLElement* e = joint->FirstChildElement(tag);
    if (e == nullptr) fail(joint, key_path, std::string("needs a <") + tag + " link=\"...\">");
    where = positions_->of(e, "link");
    return required(e, "link", key_path + "." + tag);
  }

  void read_joint(const XMLElement* e) {
    UrdfJoint joint;
    joint.name = required(e, "name", "joint");
    joint.where = positions_->of(e);
    const std::string path = "joint[" + joint.name + "]";
    const std::string type = required(e, "type", path);
    if (type == "revolute") {
      joint.type = UrdfJointType::kRevolute;
    } else if (type == "continuous") {
      joint.type = UrdfJointType::kContinuous;
    } else if (type == "prismatic") {
      joint.type = UrdfJointType::kPrismatic;
    } else if (type == "fixed") {
      joint.type = UrdfJointType::kFixed;
    } else if (type == "floating" || type == "planar") {
      fail(e, "type", path,
           in_quotes(type) +
               " joints are not supported (a serial arm has revolute, continuous, "
               "prismatic and fixed joints)");
    } else {
      fail(e, "type", path,
           "unknown joint type " + in_quotes(type) +
               "; expected revolute, continuous, prismatic or fixed" +
               did_you_mean(type, {"revolute", "continuous", "prismatic", "fixed"}));
    }
    joint.parent = link_reference(e, "parent", path, joint.parent_where);
    joint.child = link_reference(e, "child", path, joint.child_where);
    joint.X_PJ = origin(e, path);
    if (const XMLElement* a = e->FirstChildElement("axis")) {
      const auto xyz = numbers<3>(a, "xyz", path + ".axis", {1, 0, 0});
      const Eigen::Vector3d axis(xyz[0], xyz[1], xyz[2]);
      if (!(axis.norm() > 1e-12)) fail(a, "xyz", path + ".axis", "the axis must not be zero");
      joint.axis = axis.normalized();
    }
    read_limits(e, path, joint);
    if (const XMLElement* m = e->FirstChildElement("mimic")) {
      UrdfMimic mimic;
      mimic.joint = required(m, "joint", path + ".mimic");
      mimic.multiplier = number(m, "multiplier", path + ".mimic", 1.0);
      mimic.offset = number(m, "offset", path + ".mimic", 0.0);
      mimic.where = positions_->of(m, "joint");
      if (joint.type == UrdfJointType::kFixed)
        fail(m, path + ".mimic", "a fixed joint cannot mimic");
      joint.mimic = std::move(mimic);
    }
    joint_elements_.push_back(e);
    model_.joints.push_back(std::move(joint));
  }

  void read_limits(const XMLElement* e, const std::string& path, UrdfJoint& joint) {
    const XMLElement* limit = e->FirstChildElement("limit");
    const bool bounded =
        joint.type == UrdfJointType::kRevolute || joint.type == UrdfJointType::kPrismatic;
    if (limit == nullptr) {
      if (bounded)
        fail(e, path, "a revolute or prismatic joint needs <limit lower upper velocity>");
      return;
    }
    const std::string limit_path = path + ".limit";
    if (bounded) {
      // The URDF specification's defaults: a bound the file leaves out is 0.
      joint.lower = number(limit, "lower", limit_path, 0.0);
      joint.upper = number(limit, "upper", limit_path, 0.0);
      if (joint.lower > joint.upper) {
        fail(limit, "upper", limit_path, "the upper limit is below the lower limit");
      }
    }
    const double velocity =
        number(limit, "velocity", limit_path, std::numeric_limits<double>::infinity());
    if (velocity < 0.0) fail(limit, "velocity", limit_path, "must not be negative");
    // Descriptions write velocity="0" for "not specified": no speed limit then.
    if (velocity > 0.0) joint.max_speed = velocity;
  }

  void check_names() {
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < model_.links.size(); ++i) {
      const auto [at, fresh] = seen.emplace(model_.links[i].name, i);
      if (!fresh) {
        fail(link_elements_[i], "name", "link[" + model_.links[i].name + "]",
             "link name used twice (first at line " +
                 std::to_string(model_.links[at->second].where.line) + ")");
      }
    }
    seen.clear();
    for (std::size_t i = 0; i < model_.joints.size(); ++i) {
      const auto [at, fresh] = seen.emplace(model_.joints[i].name, i);
      if (!fresh) {
        fail(joint_elements_[i], "name", "joint[" + model_.joints[i].name + "]",
             "joint name used twice (first at line " +
                 std::to_string(model_.joints[at->second].where.line) + ")");
      }
    }
  }

  std::string_view text_;
  std::filesystem::path file_;
  std::optional<XmlPositions> positions_;
  UrdfModel model_;
  std::vector<const XMLElement*> link_elements_;   // parallel to model_.links
  std::vector<const XMLElement*> joint_elements_;  // parallel to model_.joints
};

}  // namespace

UrdfModel parse_urdf(std::string_view text, const std::filesystem::path& file) {
  return Reader(text, file).read();
}

UrdfModel read_urdf(const std::filesystem::path& file, const UrdfReadOptions& options) {
  std::string text;
  try {
    text = read_bounded_regular_file(file, options.max_bytes);
  } catch (const std::runtime_error& e) {
    throw UrdfError(file, {}, "", e.what());
  }
  return parse_urdf(text, file);
}

}  // namespace wiresim

// Which frame a body or an attachment is fixed to: a link frame by number or by name, or the
// world.
#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/sections.h"
#include "robot/closest_name.h"

namespace wiresim::job_detail {
namespace {

std::optional<int> link_by_name(Context& ctx, const Value& v, const LinkRange& links) {
  const auto name = read_string(ctx.diag, v);
  if (!name) return std::nullopt;
  if (!links.has_robot) {
    report(ctx.diag, v,
           fmt::format("link '{}' needs a robot, and this job has none (use 'world')",
                       excerpt(*name)));
    return std::nullopt;
  }
  if (!links.known || links.kinematics == nullptr) return std::nullopt;  // reported at the robot
  if (const auto link = links.kinematics->find_link(*name)) return *link;
  const std::vector<std::string>& names = links.kinematics->link_names();
  std::vector<std::string> candidates = names;
  candidates.emplace_back("world");  // a misspelt 'world' is the likelier typo
  const std::string suggestion = did_you_mean(*name, candidates);
  report(ctx.diag, v,
         fmt::format("the robot has no link '{}'{}; its links are {}, or 'world'", excerpt(*name),
                     suggestion, quoted_link_names(names)));
  return std::nullopt;
}

}  // namespace

std::string quoted_link_names(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 12;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i) {
    out += fmt::format("{}'{}'", i == 0 ? "" : ", ", excerpt(names[i]));
  }
  if (names.size() > kShown) out += fmt::format(", … ({} links)", names.size());
  return out;
}

std::optional<int> parse_link(Context& ctx, const std::optional<Value>& value,
                              const LinkRange& links) {
  if (!value || value->is_word("world")) return kWorldLink;
  const Value& v = *value;
  if (v.is_scalar() && !v.is_number()) return link_by_name(ctx, v, links);
  if (!v.is_number()) {
    report_expected(ctx.diag, v, "a link number, a link name or 'world'");
    return std::nullopt;
  }
  const auto n = read_int(ctx.diag, v);
  if (!n) return std::nullopt;
  if (*n < 0) {
    report(ctx.diag, v,
           fmt::format("link {} does not exist: links are 0 (base) or more, or 'world'", *n));
    return std::nullopt;
  }
  if (!links.has_robot) {
    report(ctx.diag, v,
           fmt::format("link {} needs a robot, and this job has none (use 'world')", *n));
    return std::nullopt;
  }
  if (!links.known || links.kinematics == nullptr) return *n;  // not checkable: robot broken
  const int last = links.kinematics->num_links() - 1;
  if (*n > last) {
    report(ctx.diag, v,
           links.dh ? fmt::format("link {} does not exist: the robot has {} joints, so links are "
                                  "0 (base) to {}, or 'world'",
                                  *n, last, last)
                    : fmt::format("link {} does not exist: the robot has {} link frames, 0 ('{}') "
                                  "to {} ('{}'), or a link name, or 'world'",
                                  *n, last + 1, links.kinematics->link_name(0), last,
                                  links.kinematics->link_name(last)));
    return std::nullopt;
  }
  return *n;
}

}  // namespace wiresim::job_detail

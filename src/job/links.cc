// Which frame a body or an attachment is fixed to.
#include <fmt/format.h>

#include "job/sections.h"

namespace wiresim::job_detail {

std::optional<int> parse_link(Context& ctx, const std::optional<Value>& value,
                              const LinkRange& links) {
  if (!value || value->is_word("world")) return kWorldLink;
  const Value& v = *value;
  if (!v.is_number()) {  // also a misspelt 'world'
    report_expected(ctx.diag, v, "a link number or 'world'");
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
  if (links.known && *n > links.num_joints) {
    report(ctx.diag, v,
           fmt::format("link {} does not exist: the robot has {} joints, so links are 0 (base) to "
                       "{}, or 'world'",
                       *n, links.num_joints, links.num_joints));
    return std::nullopt;
  }
  return *n;
}

}  // namespace wiresim::job_detail

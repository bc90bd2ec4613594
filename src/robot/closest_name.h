// "Did you mean" for names a user typed: links and joints of a URDF.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace wiresim {

// The candidate closest to `name` by edit distance (insertions, deletions, substitutions), if it
// is close enough to be a plausible typo (at most a third of the longer name's length, so names
// of one or two characters get no suggestion); empty otherwise. Ties go to the earlier candidate.
[[nodiscard]] std::string closest_name(std::string_view name,
                                       const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" for closest_name's answer, or "" when there is none.
[[nodiscard]] std::string did_you_mean(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace wiresim

// "did you mean ...?" for misspelt keys and choices.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wiresim::job_detail {

// Levenshtein distance (insert, delete, substitute; case-sensitive).
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to word, if it is close enough to be a plausible typo: at most 2 edits
// and fewer than half of word's characters. Ties go to the earlier candidate.
[[nodiscard]] std::optional<std::string> closest_match(
    std::string_view word, const std::vector<std::string_view>& candidates);

// "'a', 'b' or 'c'", for messages listing the accepted words.
[[nodiscard]] std::string quoted_list(const std::vector<std::string_view>& words);

}  // namespace wiresim::job_detail

#pragma once
/// "Did you mean": the known name closest to a misspelt one, by edit distance (insertions,
/// deletions, substitutions and swaps of adjacent letters each count one). A suggestion is
/// made only when the distance is small for the word's length (at most 1 for words of up
/// to 4 letters, 2 up to 8, 3 beyond), so an unrelated word gets no suggestion.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tailsim {

/// Optimal-string-alignment distance between `a` and `b`.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The closest of `known` to `given` within the distance limit; the first such name on a tie.
std::optional<std::string> nearest_name(std::string_view given,
                                        const std::vector<std::string>& known);

/// " (did you mean 'NAME'?)" for the nearest name, or "" when there is none.
std::string did_you_mean(std::string_view given, const std::vector<std::string>& known);

}  // namespace tailsim

#pragma once
// "Did you mean ...?" for names read from files: the world loader's keys and
// the SLAM configuration's fields share it, so every misspelling is answered
// the same way.

#include <string>
#include <vector>

namespace classmate {

/// The candidate closest to `word` by edit distance (insertions, deletions,
/// substitutions and swaps of neighbours each count one), or "" when none is
/// close enough to be a plausible misspelling: at most a third of the longer
/// name, and never more than 3 edits.
std::string NearestName(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for the nearest candidate, or "" when there is none.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace classmate

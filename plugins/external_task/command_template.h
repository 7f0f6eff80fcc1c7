#pragma once
// A command template such as "{planner} {domain} {problem} {plan}", split into argv
// BEFORE the placeholders are replaced, so that no path can inject words or shell syntax.

#include <map>
#include <set>
#include <string>
#include <vector>

namespace refinery::external {

/// Splits at whitespace; '...' and "..." group words (quotes removed). Throws
/// std::invalid_argument for an unterminated quote or an empty template.
std::vector<std::string> splitTemplate(const std::string& text);

/// The placeholders ({name}) used in the words; throws std::invalid_argument for a '{'
/// without '}'.
std::set<std::string> placeholders(const std::vector<std::string>& words);

/// Each word with every {name} replaced by values.at(name) (one word stays one word).
std::vector<std::string> substitute(const std::vector<std::string>& words,
                                    const std::map<std::string, std::string>& values);

}  // namespace refinery::external

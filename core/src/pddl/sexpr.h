#pragma once
// S-expressions with source positions: the first stage of the PDDL parser.

#include <string>
#include <vector>

#include "refinery/pddl/ast.h"

namespace refinery::pddl::detail {

/// A symbol (lower-cased, as PDDL is case-insensitive) or a parenthesised list.
struct SNode {
  bool is_list = false;
  std::string text;  ///< symbol, lower case
  std::vector<SNode> items;
  int line = 0;
  int column = 0;
  bool isSymbol(const char* symbol) const { return !is_list && text == symbol; }
};

/// Reads every top-level expression of `text`; ';' starts a comment to the end of the
/// line. Throws PddlError for an unbalanced parenthesis (naming file:line:column).
std::vector<SNode> readSExpressions(const std::string& text, const std::string& file);

/// The location of a node in `file`.
inline Location locationOf(const SNode& node, const std::string& file) {
  return Location{file, node.line, node.column};
}

/// Throws PddlError "file:line:column: message".
[[noreturn]] void fail(const Location& where, const std::string& message);
[[noreturn]] inline void fail(const SNode& node, const std::string& file,
                              const std::string& message) {
  fail(locationOf(node, file), message);
}

}  // namespace refinery::pddl::detail

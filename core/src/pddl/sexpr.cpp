#include "sexpr.h"

#include <cctype>
#include <string>

#include "refinery/error.h"

namespace refinery::pddl::detail {

namespace {
// Real domains nest a few dozen levels; the parser and SNode's destructor recurse once per
// level, so hostile input must be refused before it can exhaust the stack.
constexpr std::size_t kMaxNesting = 500;
}  // namespace

void fail(const Location& where, const std::string& message) {
  throw PddlError(where.str() + ": " + message);
}

std::vector<SNode> readSExpressions(const std::string& text, const std::string& file) {
  std::vector<SNode> top;
  std::vector<SNode> open;  // lists being read, innermost last
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  auto advance = [&](char c) {
    ++i;
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  };
  auto emit = [&](SNode node) {
    if (open.empty()) {
      top.push_back(std::move(node));
    } else {
      open.back().items.push_back(std::move(node));
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance(text[i]);
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      advance(c);
    } else if (c == '(') {
      if (open.size() >= kMaxNesting) {
        fail(Location{file, line, column},
             "parentheses nest deeper than " + std::to_string(kMaxNesting) + " levels");
      }
      SNode list;
      list.is_list = true;
      list.line = line;
      list.column = column;
      open.push_back(std::move(list));
      advance(c);
    } else if (c == ')') {
      if (open.empty()) fail(Location{file, line, column}, "unexpected ')'");
      SNode done = std::move(open.back());
      open.pop_back();
      emit(std::move(done));
      advance(c);
    } else {
      SNode symbol;
      symbol.line = line;
      symbol.column = column;
      while (i < text.size()) {
        const char d = text[i];
        if (d == '(' || d == ')' || d == ';' || std::isspace(static_cast<unsigned char>(d))) break;
        symbol.text += static_cast<char>(std::tolower(static_cast<unsigned char>(d)));
        advance(d);
      }
      emit(std::move(symbol));
    }
  }
  if (!open.empty()) fail(locationOf(open.back(), file), "'(' is never closed");
  return top;
}

}  // namespace refinery::pddl::detail

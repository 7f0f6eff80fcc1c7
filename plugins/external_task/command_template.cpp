#include "command_template.h"

#include <cctype>
#include <stdexcept>

namespace refinery::external {

std::vector<std::string> splitTemplate(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (char c : text) {
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else {
        word += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quote != 0) throw std::invalid_argument("unterminated quote in the command");
  if (in_word) words.push_back(word);
  if (words.empty()) throw std::invalid_argument("the command is empty");
  return words;
}

std::set<std::string> placeholders(const std::vector<std::string>& words) {
  std::set<std::string> names;
  for (const auto& w : words) {
    for (std::size_t open = w.find('{'); open != std::string::npos; open = w.find('{', open + 1)) {
      const std::size_t close = w.find('}', open);
      if (close == std::string::npos) throw std::invalid_argument("'{' without '}' in '" + w + "'");
      names.insert(w.substr(open + 1, close - open - 1));
    }
  }
  return names;
}

std::vector<std::string> substitute(const std::vector<std::string>& words,
                                    const std::map<std::string, std::string>& values) {
  std::vector<std::string> out;
  for (const auto& w : words) {
    std::string result;
    std::size_t i = 0;
    while (i < w.size()) {
      const std::size_t open = w.find('{', i);
      if (open == std::string::npos) {
        result += w.substr(i);
        break;
      }
      const std::size_t close = w.find('}', open);
      result += w.substr(i, open - i);
      result += values.at(w.substr(open + 1, close - open - 1));
      i = close + 1;
    }
    out.push_back(result);
  }
  return out;
}

}  // namespace refinery::external

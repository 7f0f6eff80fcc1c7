#include "error_text.h"

#include <sstream>

namespace refinery::app {

std::string oneLine(const std::string& message) {
  std::string out;
  std::istringstream in(message);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r");
    out += (out.empty() ? "" : " / ") + line.substr(first, last - first + 1);
  }
  return out;
}

}  // namespace refinery::app

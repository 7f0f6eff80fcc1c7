#pragma once
// The replay's JSON inside a page `run --html`, `bench --html` or `motion --html` wrote
// (docs/viewer.md): the <script id="replay-data"> element's text, parsed.
#include <string>

#include <nlohmann/json.hpp>

namespace refinery::test {

/// Null when the page has no replay data.
inline nlohmann::json replayPageData(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t start = page.find(open);
  if (start == std::string::npos) return nullptr;
  const std::size_t end = page.find("</script>", start);
  return nlohmann::json::parse(page.substr(start + open.size(), end - start - open.size()));
}

}  // namespace refinery::test

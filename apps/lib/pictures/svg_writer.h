#pragma once
// A minimal SVG (XML) text writer: elements with escaped attributes and text, indented.
// Enough for the run picture; no dependency.

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace refinery::app::detail {

using SvgAttributes = std::vector<std::pair<std::string, std::string>>;

/// "&", "<", ">", '"' and "'" as XML entities.
std::string xmlEscape(const std::string& text);
/// A number with two decimals (pixels), locale-independent.
std::string svgNumber(double value);

class SvgWriter {
 public:
  /// `<tag a="...">`; must be matched by close().
  void open(const std::string& tag, const SvgAttributes& attributes = {});
  void close();
  /// `<tag a="..."/>`, or `<tag a="...">text</tag>` when `text` is not empty.
  void leaf(const std::string& tag, const SvgAttributes& attributes, const std::string& text = "");
  /// Raw text (already XML), e.g. the prolog.
  void raw(const std::string& text);
  /// The document; every open element must be closed.
  std::string str() const;

 private:
  void indent();
  static void writeAttributes(std::ostringstream& out, const SvgAttributes& attributes);
  std::ostringstream out_;
  std::vector<std::string> open_;
};

}  // namespace refinery::app::detail

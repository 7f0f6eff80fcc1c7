#include "pictures/svg_writer.h"

#include <cstdio>

#include "refinery/error.h"

namespace refinery::app::detail {

std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svgNumber(double value) {
  // snprintf uses the "C" locale unless the program calls setlocale, which refinery does not.
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  std::string text = buffer;
  return text == "-0.00" ? "0.00" : text;
}

void SvgWriter::open(const std::string& tag, const SvgAttributes& attributes) {
  indent();
  out_ << '<' << tag;
  writeAttributes(out_, attributes);
  out_ << ">\n";
  open_.push_back(tag);
}

void SvgWriter::close() {
  if (open_.empty()) throw Error("SvgWriter: close() without an open element");
  const std::string tag = open_.back();
  open_.pop_back();
  indent();
  out_ << "</" << tag << ">\n";
}

void SvgWriter::leaf(const std::string& tag, const SvgAttributes& attributes,
                     const std::string& text) {
  indent();
  out_ << '<' << tag;
  writeAttributes(out_, attributes);
  if (text.empty()) {
    out_ << "/>\n";
  } else {
    out_ << '>' << xmlEscape(text) << "</" << tag << ">\n";
  }
}

void SvgWriter::raw(const std::string& text) {
  out_ << text;
}

std::string SvgWriter::str() const {
  if (!open_.empty()) throw Error("SvgWriter: <" + open_.back() + "> is not closed");
  return out_.str();
}

void SvgWriter::indent() {
  for (std::size_t i = 0; i < open_.size(); ++i) out_ << "  ";
}

void SvgWriter::writeAttributes(std::ostringstream& out, const SvgAttributes& attributes) {
  for (const auto& [name, value] : attributes)
    out << ' ' << name << "=\"" << xmlEscape(value) << '"';
}

}  // namespace refinery::app::detail

#pragma once
// Looking into the run picture: parse it and find elements by tag and class.

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <tinyxml2.h>

namespace refinery::test {

/// Whether the element's class attribute lists `cls`.
inline bool hasClass(const tinyxml2::XMLElement& e, const std::string& cls) {
  const char* value = e.Attribute("class");
  if (value == nullptr) return false;
  std::istringstream words(value);
  std::string word;
  while (words >> word) {
    if (word == cls) return true;
  }
  return false;
}

/// Every element below `root` (depth first) that `pred` accepts.
inline std::vector<const tinyxml2::XMLElement*> findAll(
    const tinyxml2::XMLElement* root,
    const std::function<bool(const tinyxml2::XMLElement&)>& pred) {
  std::vector<const tinyxml2::XMLElement*> out;
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    for (; e != nullptr; e = e->NextSiblingElement()) {
      if (pred(*e)) out.push_back(e);
      walk(e->FirstChildElement());
    }
  };
  if (root != nullptr) walk(root->FirstChildElement());
  return out;
}

inline std::vector<const tinyxml2::XMLElement*> byTagAndClass(const tinyxml2::XMLElement* root,
                                                              const std::string& tag,
                                                              const std::string& cls) {
  return findAll(root, [&](const tinyxml2::XMLElement& e) {
    return tag == e.Name() && (cls.empty() || hasClass(e, cls));
  });
}

/// All the text inside an element (its labels).
inline std::string textOf(const tinyxml2::XMLElement* e) {
  std::string out;
  std::function<void(const tinyxml2::XMLNode*)> walk = [&](const tinyxml2::XMLNode* n) {
    for (; n != nullptr; n = n->NextSibling()) {
      if (n->ToText() != nullptr) out += std::string(n->Value()) + "\n";
      walk(n->FirstChild());
    }
  };
  walk(e->FirstChild());
  return out;
}

inline double number(const tinyxml2::XMLElement* e, const char* attribute) {
  const char* value = e->Attribute(attribute);
  EXPECT_NE(value, nullptr) << "<" << e->Name() << "> has no " << attribute;
  return value == nullptr ? 0.0 : std::strtod(value, nullptr);
}

/// "M x,y L x,y ..." -> the points.
inline std::vector<std::pair<double, double>> pathPoints(const std::string& d) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(d);
  std::string word;
  while (in >> word) {
    if (word == "M" || word == "L") continue;
    const auto comma = word.find(',');
    if (comma == std::string::npos) continue;
    out.emplace_back(std::strtod(word.substr(0, comma).c_str(), nullptr),
                     std::strtod(word.substr(comma + 1).c_str(), nullptr));
  }
  return out;
}

}  // namespace refinery::test

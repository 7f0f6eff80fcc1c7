#include "yaml_python.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "refinery/error.h"

namespace py = pybind11;

namespace refinery::python {

namespace {

std::string floatText(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  // repr() is the shortest text that reads back as the same double.
  return py::repr(py::float_(value)).cast<std::string>();
}

}  // namespace

YAML::Node toYaml(const py::handle& value, const std::string& where) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) return YAML::Node(floatText(value.cast<double>()));
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& item : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first)) {
        throw ConfigError(where + ": a key must be a string, got " +
                          py::repr(item.first).cast<std::string>());
      }
      const std::string key = item.first.cast<std::string>();
      map[key] = toYaml(item.second, where.empty() ? key : where + "." + key);
    }
    return map;
  }
  // numpy scalars and arrays have tolist(); lists and tuples are sequences.
  if (py::hasattr(value, "tolist") && !py::isinstance<py::list>(value)) {
    return toYaml(value.attr("tolist")(), where);
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& item : value) seq.push_back(toYaml(item, where));
    return seq;
  }
  throw ConfigError(where +
                    ": cannot be written in a config: " + py::repr(value).cast<std::string>() +
                    " (use a dict, list, str, int, float, bool or None)");
}

py::object fromYaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return py::none();
  if (node.IsMap()) {
    py::dict out;
    for (const auto& item : node) out[py::str(item.first.Scalar())] = fromYaml(item.second);
    return std::move(out);
  }
  if (node.IsSequence()) {
    py::list out;
    for (const auto& item : node) out.append(fromYaml(item));
    return std::move(out);
  }
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return py::str(text);  // quoted in the file: a string
  if (text == "true" || text == "True") return py::bool_(true);
  if (text == "false" || text == "False") return py::bool_(false);
  if (!text.empty()) {
    char* end = nullptr;
    const long long integer = std::strtoll(text.c_str(), &end, 10);
    if (*end == '\0') return py::int_(integer);
    const double number = std::strtod(text.c_str(), &end);
    if (*end == '\0') return py::float_(number);
  }
  return py::str(text);
}

}  // namespace refinery::python

#pragma once
// The text an application shows for an error: the CLI prints it after "refinery: error: ",
// the Python module raises it, so both say the same thing.

#include <string>

namespace refinery::app {

/// The message on one line: a library's or a plugin's text may span several, but the
/// CLI promises one error line (scripts grep it). Line breaks become " / ".
std::string oneLine(const std::string& message);

}  // namespace refinery::app

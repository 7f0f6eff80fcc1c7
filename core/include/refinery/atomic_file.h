#pragma once
/// @file
/// Writing files so that a crash never leaves a half-written one: the text goes to a
/// temporary file in the same folder, which is then renamed over the target.

#include <filesystem>
#include <string>

namespace refinery {

/// Throws Error naming the file when it cannot be written.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace refinery

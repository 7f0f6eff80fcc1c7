#pragma once
// What two bench result folders must share byte for byte when they hold the same bench:
// every file but the clock's fields (MP time, wall time) and the table's "Command:" note.
// Used by the shard, merge and resume tests.
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace refinery::test {

/// runs.jsonl with the values of mp_time_s and wall_time_s replaced by "T".
inline std::string runsWithoutClock(const std::filesystem::path& dir) {
  static const std::regex clock("\"(mp_time_s|wall_time_s)\":[-+0-9.eE]+");
  return std::regex_replace(readTextFile(dir / "runs.jsonl"), clock, "\"$1\":T");
}

/// table1.csv with avg_mp_time_s and median_wall_s emptied.
inline std::string csvWithoutClock(const std::filesystem::path& dir) {
  std::istringstream in(readTextFile(dir / "table1.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (fields.size() >= 7) fields[3] = fields[5] = "T";  // further columns count work, not time
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
    out += "\n";
  }
  return out;
}

/// table1.md without its "Command:" line, the time columns (4: MP time, 8: median wall)
/// of the table emptied.
inline std::string markdownWithoutClock(const std::filesystem::path& dir) {
  std::istringstream in(readTextFile(dir / "table1.md"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Command:", 0) == 0) continue;
    if (line.rfind("| ", 0) == 0 && line.find("| System |") == std::string::npos) {
      std::vector<std::string> cells;
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
      if (cells.size() > 8) cells[4] = cells[8] = " T ";
      line.clear();
      for (const std::string& cell : cells) line += cell + "|";
    }
    out += line + "\n";
  }
  return out;
}

/// Every weights file, by name.
inline std::map<std::string, std::string> weightsFiles(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  if (!std::filesystem::is_directory(dir / "weights")) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "weights")) {
    files[entry.path().filename().string()] = readTextFile(entry.path());
  }
  return files;
}

}  // namespace refinery::test

/// The two folders hold the same results (each file compared on its own, for the message).
#define EXPECT_SAME_BENCH_RESULTS(a, b)                                                      \
  do {                                                                                       \
    EXPECT_EQ(::refinery::test::runsWithoutClock(a), ::refinery::test::runsWithoutClock(b)); \
    EXPECT_EQ(::refinery::test::csvWithoutClock(a), ::refinery::test::csvWithoutClock(b));   \
    EXPECT_EQ(::refinery::test::markdownWithoutClock(a),                                     \
              ::refinery::test::markdownWithoutClock(b));                                    \
    EXPECT_EQ(::refinery::test::readTextFile((a) / "table1.svg"),                            \
              ::refinery::test::readTextFile((b) / "table1.svg"));                           \
    EXPECT_EQ(::refinery::test::weightsFiles(a), ::refinery::test::weightsFiles(b));         \
  } while (0)

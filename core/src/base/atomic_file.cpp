#include "refinery/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "refinery/error.h"

namespace refinery {

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path dir =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path temp =
      dir / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path.string() + ": cannot write (cannot create " + temp.string() + ")");
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(temp, ec);
      throw Error(path.string() + ": cannot write (disk full or I/O error)");
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw Error(path.string() + ": cannot write (" + ec.message() + ")");
  }
}

}  // namespace refinery

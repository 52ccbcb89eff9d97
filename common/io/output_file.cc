#include "common/io/output_file.h"

#include <cstdio>
#include <fstream>

namespace lsnav::common {

bool WriteFileAtomically(const std::string& path, const std::string& content, std::string* error) {
  const std::string temporary = path + ".tmp";
  std::ofstream out(temporary, std::ios::binary);
  out << content;
  out.close();
  if (!out || std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    *error = path + ": cannot write file";
    return false;
  }
  return true;
}

}  // namespace lsnav::common

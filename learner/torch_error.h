#pragma once

#include <string>

namespace lsnav::learner {

// A libtorch exception's text as a short single line, for a one-line error.
inline std::string OneLine(const std::string& what) {
  std::string line = what.substr(0, 120);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return line;
}

}  // namespace lsnav::learner

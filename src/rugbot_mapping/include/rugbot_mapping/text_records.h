// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rugbot_mapping {

/**
 * @brief The records of a whitespace-separated text file, one a line (empty lines and '#'
 * comments skipped): `parse(line, &record)` reads one; a line it cannot read is an error naming
 * the file, the line number and the expected `format`.
 */
template <class Record, class Parse>
std::vector<Record> readRecords(const std::string& path, const std::string& format, Parse parse) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::vector<Record> out;
  std::string line;
  int number = 0;
  while (std::getline(f, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    Record r;
    if (!parse(in, &r)) throw std::runtime_error(path + ":" + std::to_string(number) + ": not '" + format + "'");
    out.push_back(r);
  }
  return out;
}

}  // namespace rugbot_mapping

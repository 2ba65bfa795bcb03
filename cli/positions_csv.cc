#include "positions_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace umbra::cli {
namespace {

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

double ParseNumber(const std::string& text, const std::string& where, const char* column) {
  const std::string t = Trim(text);
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(t, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (t.empty() || used != t.size()) {
    throw std::runtime_error(where + ": " + column + " '" + t + "' is not a number");
  }
  if (!std::isfinite(value)) throw std::runtime_error(where + ": " + column + " is not finite");
  return value;
}

}  // namespace

std::vector<RobotPosition> ReadPositionsCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read positions file " + path.string());
  std::string line;
  if (!std::getline(in, line) || Trim(line) != "id,x,y") {
    throw std::runtime_error(path.string() + ":1: header must be 'id,x,y'");
  }
  std::vector<RobotPosition> rows;
  std::set<int> seen;
  for (int number = 2; std::getline(in, line); ++number) {
    if (Trim(line).empty()) continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    std::vector<std::string> cells;
    std::stringstream split(line);
    for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
    if (cells.size() != 3) throw std::runtime_error(where + ": expected 3 columns id,x,y");
    const double id = ParseNumber(cells[0], where, "id");
    if (id != std::floor(id) || id <= 0 || id > 2147483647.0) {
      throw std::runtime_error(where + ": id must be a positive integer");
    }
    if (!seen.insert(static_cast<int>(id)).second) {
      throw std::runtime_error(where + ": duplicate id " + Trim(cells[0]));
    }
    rows.push_back({RobotId(static_cast<int>(id)),
                    Vec2(ParseNumber(cells[1], where, "x"), ParseNumber(cells[2], where, "y"))});
  }
  if (rows.empty()) throw std::runtime_error(path.string() + ": no positions");
  return rows;
}

}  // namespace umbra::cli

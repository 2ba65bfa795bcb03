#include "markup.h"

#include <cmath>

namespace umbra::report::internal {

std::string EscapeMarkup(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<std::size_t> EvenIndices(std::size_t n, std::size_t m) {
  std::vector<std::size_t> out;
  if (n <= m) {
    for (std::size_t k = 0; k < n; ++k) out.push_back(k);
    return out;
  }
  const double stride = static_cast<double>(n - 1) / static_cast<double>(m - 1);
  for (std::size_t k = 0; k < m; ++k)
    out.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(k) * stride)));
  return out;
}

}  // namespace umbra::report::internal

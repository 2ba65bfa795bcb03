// Helpers the SVG figure and the HTML replay share.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace umbra::report::internal {

/// `text` with <, >, & and " escaped: safe in XML and HTML text and in
/// double-quoted attributes.
std::string EscapeMarkup(const std::string& text);

/// Indices 0..n-1 thinned to at most m (>= 2), evenly, the first and the last kept.
std::vector<std::size_t> EvenIndices(std::size_t n, std::size_t m);

}  // namespace umbra::report::internal

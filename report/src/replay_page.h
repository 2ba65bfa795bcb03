// The fixed markup of replay.html (its style and scripts are in report/assets).
// Private to replay_html.cc.
// Nothing here refers to anything outside the page: the Content-Security-Policy
// forbids every fetch, so a page that tried would fail loudly, not silently.
#pragma once

#include <string_view>

namespace umbra::report::detail {

// Between <title> and the style (assets/replay.css), then the error catcher
// (assets/error_catcher.js), which catches every later error (syntax errors
// of the main script included) into data-errors.
inline constexpr std::string_view kReplayMeta = R"html(
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'">
)html";

}  // namespace umbra::report::detail

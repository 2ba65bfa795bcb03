// The live dashboard's page: one self-contained HTML document (no network
// but its own server's /events stream and /api endpoints).
#pragma once

#include <string>

namespace umbra::dashboard {

/// The page. It reads the stream's `mission`, `frame` and `event` messages
/// (docs/dashboard.md has their fields) and, given ?token= in its URL, sends
/// control requests with it. For tests it keeps on <body>: data-ready (1 once
/// a frame is drawn), data-frames (frames received), data-robots (robots
/// drawn), data-positions ("x y" per robot, mission order), data-h (the last H), data-lost (ids
/// shown lost), data-version (mission version), data-history (H rows from before the page opened)
/// and data-errors (script errors).
std::string Page();

}  // namespace umbra::dashboard

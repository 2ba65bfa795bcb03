// The map drawing shared by replay.html and the live dashboard: one
// JavaScript function, UmbraMap, that both pages embed.
#pragma once

#include <string_view>

#include "umbra/report/assets.h"  // generated from report/assets at build time

namespace umbra::report {

/// Catches every later script error (syntax errors of the main script
/// included) into <body data-errors>, which the browser tests read. Goes in
/// <head>, before any other script (assets/error_catcher.js).
using assets::kErrorCatcher;

/// `UmbraMap(canvas, region, width)`: the map drawing both pages embed
/// (assets/umbra_map.js, whose comment documents it).
using assets::kMapScript;

}  // namespace umbra::report

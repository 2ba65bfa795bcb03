#include "umbra/dashboard/page.h"

#include <string_view>

#include "umbra/dashboard/assets.h"  // generated from dashboard/assets at build time
#include "umbra/report/map_script.h"

namespace umbra::dashboard {
namespace {

constexpr std::string_view kHead = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>Umbra live</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<style>
)html";

// After assets::kDashboardStyle.
constexpr std::string_view kStyleEnd = R"html(</style>
<script>)html";

// After report::kErrorCatcher.
constexpr std::string_view kHeadEnd = R"html(</script>
</head>
<body data-ready="0" data-frames="0">
<h1>Umbra live: <span id="name">waiting for the mission</span></h1>
<p class="info">t = <span id="time">-</span> s &middot; H = <span id="h">-</span> &middot;
live <span id="live">-</span> &middot; mission version <span id="version">-</span> &middot;
stream: <span id="link">connecting</span></p>
<p class="info controls" id="controls">
<button id="pause-all">Pause all</button><button id="resume-all">Resume all</button>
<button id="stop-run">Stop the run</button> <span id="control-error"></span></p>
<p class="info" id="read-only" hidden>Read-only: open the URL with the token printed at start to control the team.</p>
<div class="row">
<div><canvas id="map"></canvas><canvas id="plot"></canvas>
<div id="events"></div></div>
<div><div id="editor" hidden><h1>Mission</h1>
<p class="info">Drag a mean on the map, or edit below; then publish. The team re-deploys from where it is.</p>
<p class="info">k1 <input id="k1" size="6"> k2 <input id="k2" size="6">
<button id="publish">Publish</button><button id="discard">Discard</button>
<span id="mission-state"></span></p>
<p id="mission-error" class="lost"></p>
<table id="components"><thead><tr><th>kind</th><th>x m</th><th>y m</th><th>weight</th></tr></thead><tbody></tbody></table>
</div>
<table id="agents"><thead><tr><th>id</th><th>state</th><th>|d| m</th><th>converged</th>
<th>heard s ago</th><th>version</th><th>contacts</th><th>restarts</th><th></th></tr></thead><tbody></tbody></table></div>
</div>
<script src="/boot.js"></script>
<script>
)html";

}  // namespace

std::string Page() {
  std::string page(kHead);
  page += assets::kDashboardStyle;
  page += kStyleEnd;
  page += report::kErrorCatcher;
  page += kHeadEnd;
  page += report::kMapScript;
  page += assets::kDashboardScript;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace umbra::dashboard

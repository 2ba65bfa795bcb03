// The live dashboard's script (dashboard/src/page.cc embeds it after
// report/assets/umbra_map.js and /boot.js, which defines `boot`).
(function () {
  'use strict';
  var body = document.body;
  var token = new URLSearchParams(window.location.search).get('token') || '';
  var mission = null, M = null, last = null, frames = 0;
  var trails = {}, kTrail = 400, series = [], kSeries = 6000;
  var plot = document.getElementById('plot'), plotW = 640, plotH = 180;
  var pctx = UmbraMap.setup(plot, plotW, plotH);
  document.getElementById('read-only').hidden = token !== '';
  document.getElementById('controls').hidden = token === '';

  function text(id, value) { document.getElementById(id).textContent = value; }
  function control(request) {
    text('control-error', '');
    fetch('/api/command', {method: 'POST', headers: {'Content-Type': 'application/json', 'X-Umbra-Token': token},
                           body: JSON.stringify(request)})
      .then(function (r) { return r.json().then(function (j) { if (!r.ok) text('control-error', j.error || r.status); }); })
      .catch(function (e) { text('control-error', String(e)); });
  }
  document.getElementById('pause-all').onclick = function () { control({action: 'pause', robot: 0}); };
  document.getElementById('resume-all').onclick = function () { control({action: 'resume', robot: 0}); };
  document.getElementById('stop-run').onclick = function () { control({action: 'stop', robot: 0}); };

  // The mission being edited (null: none): k1, k2 and the components.
  var draft = null, dragging = null;
  function ensureDraft() {
    if (!draft) draft = JSON.parse(JSON.stringify({k1: mission.k1, k2: mission.k2, interest: mission.interest,
                                                   avoid: mission.avoid}));
    text('mission-state', 'edited, not published');
    return draft;
  }
  function components() { var d = draft || mission; return d.interest.map(function (g) { return ['interest', g]; })
                                                       .concat(d.avoid.map(function (g) { return ['avoid', g]; })); }
  function fillEditor() {
    var d = draft || mission;
    document.getElementById('k1').value = String(d.k1); document.getElementById('k2').value = String(d.k2);
    var rows = components().map(function (entry, k) {
      var tr = document.createElement('tr'), td = document.createElement('td');
      td.textContent = entry[0] === 'interest' ? '\u25bd interest' : '\u25b3 avoid'; tr.appendChild(td);
      [['x', 0], ['y', 1], ['weight', -1]].forEach(function (field) {
        var cell = document.createElement('td'), input = document.createElement('input');
        input.value = String(field[1] >= 0 ? entry[1].mean[field[1]] : entry[1].weight);
        input.onchange = function () {
          ensureDraft();
          var target = components()[k][1];  // the draft's copy
          if (field[1] >= 0) target.mean[field[1]] = Number(input.value); else target.weight = Number(input.value);
          draw();
        };
        cell.appendChild(input); tr.appendChild(cell);
      });
      return tr;
    });
    var tbody = document.querySelector('#components tbody');
    tbody.replaceChildren.apply(tbody, rows);
  }
  ['k1', 'k2'].forEach(function (k) {
    document.getElementById(k).onchange = function () { ensureDraft()[k] = Number(this.value); };
  });
  document.getElementById('discard').onclick = function () { draft = null; text('mission-state', ''); text('mission-error', ''); fillEditor(); draw(); };
  document.getElementById('publish').onclick = function () {
    if (!draft) return;
    text('mission-error', ''); text('mission-state', 'publishing');
    fetch('/api/mission', {method: 'POST', headers: {'Content-Type': 'application/json', 'X-Umbra-Token': token},
                           body: JSON.stringify(draft)})
      .then(function (r) { return r.json().then(function (j) {
        if (r.ok) { draft = null; text('mission-state', 'published; waiting for the new version'); }
        else { text('mission-state', 'not published'); text('mission-error', j.error || String(r.status)); }
      }); })
      .catch(function (e) { text('mission-error', String(e)); });
  };
  var mapCanvas = document.getElementById('map');
  function canvasPoint(e) { var b = mapCanvas.getBoundingClientRect(); return [e.clientX - b.left, e.clientY - b.top]; }
  mapCanvas.addEventListener('mousedown', function (e) {
    if (!token || !M) return;
    var p = canvasPoint(e), best = null, bestD = 12;
    components().forEach(function (entry, k) {
      var d = Math.hypot(M.X(entry[1].mean) - p[0], M.Y(entry[1].mean) - p[1]);
      if (d < bestD) { bestD = d; best = k; }
    });
    if (best !== null) { ensureDraft(); dragging = best; e.preventDefault(); }
  });
  window.addEventListener('mousemove', function (e) {
    if (dragging === null) return;
    var p = canvasPoint(e), w = M.toWorld(p[0], p[1]);
    components()[dragging][1].mean = [Number(w[0].toFixed(3)), Number(w[1].toFixed(3))];
    draw();
  });
  window.addEventListener('mouseup', function () { if (dragging !== null) { dragging = null; fillEditor(); } });

  function onMission(m) {
    mission = m;
    document.getElementById('editor').hidden = token === '';
    if (!draft) { text('mission-state', ''); fillEditor(); }
    M = UmbraMap(document.getElementById('map'), m.region, 640);
    text('name', m.name); text('version', String(m.version));
    body.setAttribute('data-version', String(m.version));
    draw();
  }

  function drawPlot() {
    pctx.fillStyle = '#fff'; pctx.fillRect(0, 0, plotW, plotH);
    if (series.length < 1) return;
    var t0 = series[0].t, t1 = Math.max(series[series.length - 1].t, t0 + 1e-9);
    var lo = Infinity, hi = -Infinity;
    series.forEach(function (s) { [s.H, s.coverage_term, s.exposure_term].forEach(function (v) { lo = Math.min(lo, v); hi = Math.max(hi, v); }); });
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    var pl = 64, pr = 12, pt = 12, pb = 28;
    function PX(t) { return pl + (t - t0) / (t1 - t0) * (plotW - pl - pr); }
    function PY(v) { return plotH - pb - (v - lo) / (hi - lo) * (plotH - pt - pb); }
    pctx.strokeStyle = '#888'; pctx.lineWidth = 1; pctx.strokeRect(pl, pt, plotW - pl - pr, plotH - pt - pb);
    pctx.fillStyle = '#111'; pctx.font = '11px sans-serif'; pctx.textAlign = 'right';
    pctx.fillText(hi.toPrecision(5), pl - 4, pt + 9); pctx.fillText(lo.toPrecision(5), pl - 4, plotH - pb);
    pctx.textAlign = 'left'; pctx.fillText(t0.toFixed(1) + ' s', pl, plotH - pb + 14);
    pctx.textAlign = 'right'; pctx.fillText(t1.toFixed(1) + ' s', plotW - pr, plotH - pb + 14);
    // H = k1·coverage − k2·exposure: the two terms and their sum.
    [['H', 'H', '#1565c0'], ['coverage_term', 'k1\u00b7coverage', '#2e7d32'],
     ['exposure_term', '\u2212k2\u00b7exposure', '#c62828']].forEach(function (line, k) {
      pctx.strokeStyle = line[2]; pctx.lineWidth = 1.5; pctx.beginPath();
      series.forEach(function (s, i) {
        if (i) pctx.lineTo(PX(s.t), PY(s[line[0]])); else pctx.moveTo(PX(s.t), PY(s[line[0]]));
      });
      pctx.stroke();
      pctx.fillStyle = line[2]; pctx.textAlign = 'left';
      pctx.fillText(line[1], pl + 6 + 110 * k, pt + 12);
    });
  }

  function drawTable(f) {
    var rows = f.robots.map(function (r) {
      var tr = document.createElement('tr');
      var cells = [String(r.id), r.state, r.d === null ? '-' : r.d.toExponential(2), r.converged ? 'yes' : 'no',
                   r.heard_ago === null ? '-' : r.heard_ago.toFixed(1), r.version === null ? '-' : String(r.version),
                   r.contacts.join(' '), String(r.restarts)];
      cells.forEach(function (c, k) {
        var td = document.createElement('td'); td.textContent = c;
        if (k === 1) td.className = r.state;
        tr.appendChild(td);
      });
      var td = document.createElement('td');
      if (token) {
        ['pause', 'resume'].forEach(function (a) {
          var b = document.createElement('button'); b.textContent = a;
          b.onclick = function () { control({action: a, robot: r.id}); };
          td.appendChild(b);
        });
      }
      tr.appendChild(td);
      return tr;
    });
    var tbody = document.querySelector('#agents tbody');
    tbody.replaceChildren.apply(tbody, rows);
  }

  function draw() {
    if (!M) return;
    M.clear();
    var f = last && last.version === mission.version ? last : null;
    if (f) M.cells(f.robots.map(function (r) { return r.cell; }));
    M.region();
    var shown = draft || mission;  // an unpublished edit is drawn as it would be
    shown.interest.forEach(function (g) { M.ellipse(g.mean, g.cov, draft ? '#ef6c00' : '#2e7d32'); });
    shown.avoid.forEach(function (g) { M.ellipse(g.mean, g.cov, draft ? '#ef6c00' : '#c62828'); });
    M.means(shown.interest.map(function (g) { return g.mean; }), shown.avoid.map(function (g) { return g.mean; }));
    if (!f) return;
    var ctx = M.ctx;
    ctx.strokeStyle = '#000'; ctx.lineWidth = 1;
    f.robots.forEach(function (r) {
      var path = trails[r.id] || [];
      ctx.beginPath();
      path.forEach(function (p, k) { if (k) ctx.lineTo(M.X(p), M.Y(p)); else ctx.moveTo(M.X(p), M.Y(p)); });
      ctx.stroke();
    });
    var points = f.robots.map(function (r) { return r.x === null ? null : [r.x, r.y]; });
    M.bodies(points, f.robots.map(function (r) { return r.r; }), mission.touching);
    M.labels(points, f.robots.map(function (r) { return r.id; }), f.robots.map(function (r) {
      return r.state === 'lost' ? '#c62828' : r.state === 'stale' ? '#ef6c00' : r.state === 'waiting' ? '#999' : null;
    }));
  }

  function onFrame(f) {
    last = f; frames += 1;
    f.robots.forEach(function (r) {
      if (r.x === null) return;
      var path = trails[r.id] || (trails[r.id] = []);
      var end = path[path.length - 1];
      if (!end || end[0] !== r.x || end[1] !== r.y) path.push([r.x, r.y]);
      if (path.length > kTrail) path.shift();
    });
    series.push({t: f.t, H: f.H, coverage_term: f.coverage_term, exposure_term: f.exposure_term});
    if (series.length > kSeries) series.shift();
    text('time', f.t.toFixed(1)); text('h', f.H.toPrecision(8));
    text('live', f.live + '/' + f.expected + (f.converged ? ', converged' : ''));
    draw(); drawPlot(); drawTable(f);
    body.setAttribute('data-frames', String(frames));
    body.setAttribute('data-h', String(f.H));
    body.setAttribute('data-robots', String(f.robots.filter(function (r) { return r.x !== null; }).length));
    body.setAttribute('data-positions', f.robots.map(function (r) {
      return r.x === null ? '-' : r.x.toFixed(3) + ' ' + r.y.toFixed(3);
    }).join(','));
    body.setAttribute('data-lost', f.robots.filter(function (r) { return r.state === 'lost'; })
                                           .map(function (r) { return r.id; }).join(','));
    if (M) body.setAttribute('data-ready', '1');
  }

  function onEvent(e) {
    var div = document.createElement('div');
    div.textContent = (e.t === null ? '' : e.t.toFixed(1) + ' s  ') + e.text;
    var list = document.getElementById('events');
    list.insertBefore(div, list.firstChild);
    while (list.childNodes.length > 200) list.removeChild(list.lastChild);
  }

  // The state when the page was served, so that it draws before its load event.
  var boot = window.UMBRA_BOOT || {};
  // The curve before this page was opened (the supervisor keeps it once a second).
  series = ((boot.kept || {}).history || []).map(function (row) {
    return {t: row[0], H: row[1], coverage_term: row[2], exposure_term: row[3]};
  });
  body.setAttribute('data-history', String(series.length));
  if (boot.mission) onMission(boot.mission);
  if (boot.mission && boot.frame) onFrame(boot.frame);
  var stream = new EventSource('/events');
  stream.onopen = function () { text('link', 'live'); };
  stream.onerror = function () { text('link', 'reconnecting'); };
  stream.addEventListener('mission', function (e) { onMission(JSON.parse(e.data)); });
  stream.addEventListener('frame', function (e) { onFrame(JSON.parse(e.data)); });
  stream.addEventListener('event', function (e) { onEvent(JSON.parse(e.data)); });
})();

(function () {
  'use strict';
  var D = JSON.parse(document.getElementById('replay-data').textContent);
  var n = D.ids.length, F = D.t.length;
  var body = document.body;
  document.getElementById('robot-count').textContent = String(n);
  document.getElementById('frame-count').textContent = String(F);

  var map = document.getElementById('map'), plot = document.getElementById('plot');
  var slider = document.getElementById('slider'), button = document.getElementById('play');
  var speed = document.getElementById('speed');
  var timeLabel = document.getElementById('time-label'), hLabel = document.getElementById('h-label');
  var M = UmbraMap(map, D.region, 640);
  var mapW = M.width, mapH = M.height, X = M.X, Y = M.Y, ctx = M.ctx;
  var setup = UmbraMap.setup;
  var plotW = 640, plotH = 180;
  var pctx = setup(plot, plotW, plotH);
  var trail = document.createElement('canvas');
  var tctx = setup(trail, mapW, mapH);
  var plotBack = document.createElement('canvas');
  var bctx = setup(plotBack, plotW, plotH);

  function position(f, r) {
    var row = D.frames[f];
    return row[2 * r] === null ? null : [row[2 * r], row[2 * r + 1]];
  }
  function positions(f) {
    var out = [];
    for (var r = 0; r < n; r++) out.push(position(f, r));
    return out;
  }

  // Trajectories so far, drawn incrementally on an offscreen canvas. Every
  // kSnapshot frames a copy is kept, so a seek backwards redraws at most
  // kSnapshot frames instead of the whole run.
  var kSnapshot = 100, snapshots = {}, trailFrame = -1;
  function restoreTrails(f) {
    var s = Math.floor(f / kSnapshot) * kSnapshot;
    while (s > 0 && !snapshots[s]) s -= kSnapshot;
    tctx.save(); tctx.setTransform(1, 0, 0, 1, 0, 0);
    tctx.clearRect(0, 0, trail.width, trail.height);
    if (snapshots[s]) tctx.drawImage(snapshots[s], 0, 0);
    tctx.restore();
    trailFrame = snapshots[s] ? s : 0;
  }
  // Level 0: black; levels 1..8: the shades of red of figure.svg (D.seen).
  function seenColour(level) {
    var s = level / 8, c = [198, 40, 40];
    return 'rgb(' + c.map(function (v) { return Math.round(255 - s * (255 - v)); }).join(',') + ')';
  }
  function drawSegments(from, to) {
    tctx.lineJoin = 'round'; tctx.lineCap = 'round';
    for (var level = 0; level <= (D.seen.length ? 8 : 0); level++) {
      tctx.strokeStyle = level ? seenColour(level) : '#000'; tctx.lineWidth = level ? 3 : 1.2;
      tctx.beginPath();
      for (var r = 0; r < n; r++) {
        var prev = position(from, r);
        for (var g = from + 1; g <= to; g++) {
          var p = position(g, r);
          var at = D.seen.length ? D.seen[g][r] : 0;
          if (p && prev && (level === 0 || at === level)) { tctx.moveTo(X(prev), Y(prev)); tctx.lineTo(X(p), Y(p)); }
          if (p) prev = p;
        }
      }
      tctx.stroke();
    }
  }
  if (D.seen.length) {
    document.getElementById('seen-label').textContent = '; darkest red: \u03c6\u2082 = ' + D.seen_top.toPrecision(3);
  }
  function extendTrails(f) {
    if (trailFrame < 0 || f < trailFrame) restoreTrails(f);
    while (trailFrame < f) {
      var next = Math.min(f, (Math.floor(trailFrame / kSnapshot) + 1) * kSnapshot);
      drawSegments(trailFrame, next);
      trailFrame = next;
      if (next % kSnapshot === 0 && !snapshots[next]) {
        var copy = document.createElement('canvas');
        copy.width = trail.width; copy.height = trail.height;
        copy.getContext('2d').drawImage(trail, 0, 0);
        snapshots[next] = copy;
      }
    }
  }

  // H(t): the curve once, offscreen; a marker per frame.
  var t0 = F ? D.t[0] : 0, t1 = F ? D.t[F - 1] : 1;
  var hmin = Infinity, hmax = -Infinity;
  D.H.forEach(function (h) { if (h !== null) { hmin = Math.min(hmin, h); hmax = Math.max(hmax, h); } });
  if (!(hmax > hmin)) { hmin = (isFinite(hmin) ? hmin : 0) - 1; hmax = hmin + 2; }
  var pl = 64, pr = 12, pt = 12, pb = 28;
  function PX(t) { return pl + (t - t0) / Math.max(t1 - t0, 1e-12) * (plotW - pl - pr); }
  function PY(h) { return plotH - pb - (h - hmin) / (hmax - hmin) * (plotH - pt - pb); }
  function drawPlotBack() {
    bctx.fillStyle = '#fff'; bctx.fillRect(0, 0, plotW, plotH);
    bctx.strokeStyle = '#888'; bctx.lineWidth = 1;
    bctx.strokeRect(pl, pt, plotW - pl - pr, plotH - pt - pb);
    bctx.fillStyle = '#111'; bctx.font = '11px sans-serif';
    bctx.textAlign = 'right';
    bctx.fillText(hmax.toPrecision(5), pl - 4, pt + 9);
    bctx.fillText(hmin.toPrecision(5), pl - 4, plotH - pb);
    bctx.fillText('H', pl - 4, (plotH - pb + pt) / 2 + 4);
    bctx.textAlign = 'left'; bctx.fillText(t0.toFixed(1) + ' s', pl, plotH - pb + 14);
    bctx.textAlign = 'right'; bctx.fillText(t1.toFixed(1) + ' s', plotW - pr, plotH - pb + 14);
    bctx.textAlign = 'center'; bctx.fillText('t', (pl + plotW - pr) / 2, plotH - pb + 14);
    bctx.strokeStyle = '#1565c0'; bctx.lineWidth = 1.5;
    bctx.beginPath();
    var started = false;
    for (var f = 0; f < F; f++) {
      if (D.H[f] === null) continue;
      if (started) bctx.lineTo(PX(D.t[f]), PY(D.H[f])); else bctx.moveTo(PX(D.t[f]), PY(D.H[f]));
      started = true;
    }
    bctx.stroke();
  }

  var frame = 0, cachedFrame = -1, cachedCells = [];
  function draw() {
    M.clear();
    var points = F ? positions(frame) : [];
    if (F) {
      if (cachedFrame !== frame) { cachedCells = UmbraMap.voronoi(D.region, points); cachedFrame = frame; }
      M.cells(cachedCells);
    }
    M.region();
    M.means(D.interest, D.avoid);
    if (F) {
      extendTrails(frame);
      ctx.drawImage(trail, 0, 0, mapW, mapH);
      M.bodies(points, D.radii, D.touching);
      M.labels(points, D.ids);
    }
    pctx.drawImage(plotBack, 0, 0, plotW, plotH);
    if (F) {
      var x = PX(D.t[frame]);
      pctx.strokeStyle = '#d32f2f'; pctx.lineWidth = 1;
      pctx.beginPath(); pctx.moveTo(x, pt); pctx.lineTo(x, plotH - pb); pctx.stroke();
      if (D.H[frame] !== null) {
        pctx.fillStyle = '#d32f2f';
        pctx.beginPath(); pctx.arc(x, PY(D.H[frame]), 4, 0, 2 * Math.PI); pctx.fill();
      }
      timeLabel.textContent = D.t[frame].toFixed(2);
      hLabel.textContent = D.H[frame] === null ? '-' : D.H[frame].toPrecision(8);
    }
    slider.value = String(frame);
    body.setAttribute('data-frame', String(frame));
  }

  // Playback runs the whole run in 20 s at speed 1, on requestAnimationFrame.
  var playing = false, simTime = t0, lastStamp = null;
  function frameAt(t) {
    var a = 0, b = F - 1;
    while (a < b) { var m = (a + b + 1) >> 1; if (D.t[m] <= t) a = m; else b = m - 1; }
    return a;
  }
  function setPlaying(on) {
    playing = on && F > 1;
    button.textContent = playing ? 'Pause' : 'Play';
    lastStamp = null;
    if (playing) window.requestAnimationFrame(tick);
  }
  function tick(stamp) {
    if (!playing) return;
    if (lastStamp !== null) {
      simTime += (stamp - lastStamp) / 1000 * (t1 - t0) / 20 * Number(speed.value);
    }
    lastStamp = stamp;
    if (simTime >= t1) { simTime = t1; frame = F - 1; draw(); setPlaying(false); return; }
    var f = frameAt(simTime);
    if (f !== frame) { frame = f; draw(); }
    window.requestAnimationFrame(tick);
  }
  function seekFraction(x) {
    frame = Math.max(0, Math.min(F - 1, Math.round(x * (F - 1))));
    simTime = F ? D.t[frame] : t0;
    draw();
  }
  function hashFraction() {
    var m = /(?:^#|&)t=([0-9]*\.?[0-9]+)/.exec(window.location.hash);
    return m ? Math.max(0, Math.min(1, parseFloat(m[1]))) : null;
  }

  slider.min = '0'; slider.max = String(Math.max(F - 1, 0)); slider.step = '1';
  slider.disabled = F < 2; button.disabled = F < 2;
  slider.addEventListener('input', function () {
    frame = Number(slider.value); simTime = D.t[frame]; draw();
  });
  button.addEventListener('click', function () {
    if (!playing && frame >= F - 1) { frame = 0; simTime = t0; draw(); }
    setPlaying(!playing);
  });
  document.addEventListener('keydown', function (e) {
    if (e.key === ' ' && e.target === document.body) { e.preventDefault(); button.click(); }
  });
  window.addEventListener('hashchange', function () {
    var x = hashFraction();
    if (x !== null) { setPlaying(false); seekFraction(x); }
  });

  drawPlotBack();
  var start = hashFraction();
  seekFraction(start === null ? 0 : start);
  body.setAttribute('data-ready', '1');
  if (start === null) setPlaying(true);
})();

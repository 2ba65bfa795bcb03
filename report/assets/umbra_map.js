// UmbraMap(canvas, region, width): a canvas sized to the region's box (y up,
// metres to CSS pixels) and the drawing of region, Voronoi cells, density
// means (▽ interest, △ avoid), σ ellipses, bodies with contact bars and robot
// labels, and toWorld(px, py) back to metres. Points are [x, y] or null (robot
// not heard). Also UmbraMap.setup(canvas, w, h) (a 2-D context at the
// device's pixel ratio) and UmbraMap.voronoi(region, points) (one cell per
// point, null for a null point). Shared by replay.html and the live dashboard.
function UmbraMap(canvas, region, width) {
  'use strict';
  var lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  region.forEach(function (p) {
    lo[0] = Math.min(lo[0], p[0]); lo[1] = Math.min(lo[1], p[1]);
    hi[0] = Math.max(hi[0], p[0]); hi[1] = Math.max(hi[1], p[1]);
  });
  var margin = 28;
  var scale = (width - 2 * margin) / Math.max(hi[0] - lo[0], 1e-9);
  var height = Math.min(Math.ceil((hi[1] - lo[1]) * scale + 2 * margin), 900);
  scale = Math.min(scale, (height - 2 * margin) / Math.max(hi[1] - lo[1], 1e-9));
  function X(p) { return margin + (p[0] - lo[0]) * scale; }
  function Y(p) { return height - margin - (p[1] - lo[1]) * scale; }
  var ctx = UmbraMap.setup(canvas, width, height);
  function path(poly) {
    ctx.beginPath();
    poly.forEach(function (p, k) { if (k) ctx.lineTo(X(p), Y(p)); else ctx.moveTo(X(p), Y(p)); });
    ctx.closePath();
  }
  function triangle(p, down) {
    var x = X(p), y = Y(p), r = 7, d = down ? 1 : -1;
    ctx.beginPath();
    ctx.moveTo(x - r, y - d * r * 0.6); ctx.lineTo(x + r, y - d * r * 0.6); ctx.lineTo(x, y + d * r);
    ctx.closePath(); ctx.stroke();
  }
  return {
    ctx: ctx, width: width, height: height, X: X, Y: Y, pxPerM: scale,
    // CSS pixels on the canvas back to metres.
    toWorld: function (px, py) { return [lo[0] + (px - margin) / scale, lo[1] + (height - margin - py) / scale]; },
    clear: function () { ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, width, height); },
    region: function () { ctx.strokeStyle = '#d32f2f'; ctx.lineWidth = 2; path(region); ctx.stroke(); },
    cells: function (cells, colour) {
      ctx.strokeStyle = colour || '#1565c0'; ctx.lineWidth = 1.2;
      cells.forEach(function (c) { if (c && c.length >= 3) { path(c); ctx.stroke(); } });
    },
    // means: [x, y] each; ▽ for interest, △ for avoid.
    means: function (interest, avoid) {
      ctx.strokeStyle = '#000'; ctx.lineWidth = 1.4;
      interest.forEach(function (p) { triangle(p, true); });
      avoid.forEach(function (p) { triangle(p, false); });
    },
    // The 1σ ellipse of a covariance [sxx, sxy, syy] around mean.
    ellipse: function (mean, cov, colour) {
      var a = cov[0], b = cov[1], c = cov[2], tr = (a + c) / 2, det = Math.sqrt(Math.max(0, tr * tr - (a * c - b * b)));
      var l1 = tr + det, l2 = Math.max(0, tr - det), angle = Math.abs(b) > 1e-300 ? Math.atan2(l1 - a, b) : (a >= c ? 0 : Math.PI / 2);
      ctx.strokeStyle = colour; ctx.lineWidth = 1; ctx.setLineDash([4, 3]);
      ctx.beginPath();
      ctx.ellipse(X(mean), Y(mean), Math.sqrt(l1) * scale, Math.sqrt(l2) * scale, -angle, 0, 2 * Math.PI);
      ctx.stroke(); ctx.setLineDash([]);
    },
    // Bodies to scale, and a bar across each pair within `touching` m.
    bodies: function (points, radii, touching) {
      ctx.fillStyle = 'rgba(144,164,174,0.45)'; ctx.strokeStyle = '#37474f'; ctx.lineWidth = 1;
      points.forEach(function (q, b) {
        var rad = radii ? radii[b] : 0;
        if (!q || !(rad > 0)) return;
        ctx.beginPath(); ctx.arc(X(q), Y(q), rad * scale, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      });
      ctx.strokeStyle = '#e65100'; ctx.lineWidth = 3;
      for (var a = 0; a < points.length && radii; a++) {
        for (var c = a + 1; c < points.length; c++) {
          var pa = points[a], pc = points[c], ra = radii[a], rc = radii[c];
          if (!pa || !pc || !(ra + rc > 0)) continue;
          var dx = pc[0] - pa[0], dy = pc[1] - pa[1], dist = Math.sqrt(dx * dx + dy * dy);
          if (dist - ra - rc > touching || dist <= 0) continue;
          var mx = pa[0] + dx * ra / (ra + rc), my = pa[1] + dy * ra / (ra + rc);
          var ux = -dy / dist * 5 / scale, uy = dx / dist * 5 / scale;
          ctx.beginPath(); ctx.moveTo(X([mx + ux, my + uy]), Y([mx + ux, my + uy]));
          ctx.lineTo(X([mx - ux, my - uy]), Y([mx - ux, my - uy])); ctx.stroke();
        }
      }
    },
    // A dot and the id beside every point; colours[i] overrides black.
    labels: function (points, ids, colours) {
      ctx.font = '13px sans-serif';
      points.forEach(function (p, r) {
        if (!p) return;
        ctx.fillStyle = colours && colours[r] ? colours[r] : '#000';
        ctx.beginPath(); ctx.arc(X(p), Y(p), 3.5, 0, 2 * Math.PI); ctx.fill();
        ctx.fillText(String(ids[r]), X(p) + 5, Y(p) - 5);
      });
    }
  };
}
UmbraMap.setup = function (canvas, w, h) {
  var ratio = window.devicePixelRatio || 1;
  canvas.width = Math.round(w * ratio); canvas.height = Math.round(h * ratio);
  canvas.style.width = w + 'px'; canvas.style.height = h + 'px';
  var c = canvas.getContext('2d');
  c.setTransform(ratio, 0, 0, ratio, 0, 0);
  return c;
};
// Voronoi cells: the region clipped by every bisector, O(n^2) half-planes.
UmbraMap.voronoi = function (region, points) {
  function clip(poly, a, b, c) {  // keeps a*x + b*y <= c
    var out = [];
    for (var k = 0; k < poly.length; k++) {
      var p = poly[k], q = poly[(k + 1) % poly.length];
      var fp = a * p[0] + b * p[1] - c, fq = a * q[0] + b * q[1] - c;
      if (fp <= 0) out.push(p);
      if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
        var s = fp / (fp - fq);
        out.push([p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]);
      }
    }
    return out;
  }
  return points.map(function (xi, i) {
    if (!xi) return null;
    var poly = region;
    for (var j = 0; j < points.length && poly.length >= 3; j++) {
      var xj = points[j];
      if (j === i || !xj) continue;
      poly = clip(poly, 2 * (xj[0] - xi[0]), 2 * (xj[1] - xi[1]),
                  xj[0] * xj[0] + xj[1] * xj[1] - xi[0] * xi[0] - xi[1] * xi[1]);
    }
    return poly.length >= 3 ? poly : null;
  });
};

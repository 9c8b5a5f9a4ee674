// Shared by the report's pages: checks on SVG labels (SvgLabels.textOverlaps).
var SvgLabels = (function () {
  'use strict';

  // the four corners of a text element's drawn box (its box turned by its transform)
  function quad(t) {
    var b = t.getBBox(), m = t.getCTM();
    return [[b.x, b.y], [b.x + b.width, b.y], [b.x + b.width, b.y + b.height],
            [b.x, b.y + b.height]].map(function (p) {
      return [m.a * p[0] + m.c * p[1] + m.e, m.b * p[0] + m.d * p[1] + m.f];
    });
  }
  // whether two convex quads are apart: some edge normal separates them
  function apart(p, q) {
    return [p, q].some(function (r) {
      return r.some(function (a, i) {
        var b = r[(i + 1) % r.length], nx = a[1] - b[1], ny = b[0] - a[0];
        var dot = function (c) { return nx * c[0] + ny * c[1]; };
        var lo1 = Math.min.apply(null, p.map(dot)), hi1 = Math.max.apply(null, p.map(dot));
        var lo2 = Math.min.apply(null, q.map(dot)), hi2 = Math.max.apply(null, q.map(dot));
        return hi1 <= lo2 || hi2 <= lo1;
      });
    });
  }
  // the number of pairs of text elements of an SVG whose drawn boxes overlap (labels must not)
  function textOverlaps(svg) {
    var quads = Array.prototype.map.call(svg.querySelectorAll('text'), quad), n = 0;
    for (var i = 0; i < quads.length; i++)
      for (var j = i + 1; j < quads.length; j++) if (!apart(quads[i], quads[j])) n++;
    return n;
  }

  return {textOverlaps: textOverlaps};
})();

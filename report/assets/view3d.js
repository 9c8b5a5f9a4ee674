// Shared by the report's pages: orthographic 3-D views on a canvas (triangles shaded by their
// normals, painted farthest first), what a view drew as data-* attributes, drag to rotate.
var GraspView = (function () {
  'use strict';

  // ---- 3-D views: a rotation whose rows are (right, up, toward the viewer), orthographic
  function mul(a, b) {
    var c = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    for (var i = 0; i < 3; i++)
      for (var j = 0; j < 3; j++)
        for (var k = 0; k < 3; k++) c[i][j] += a[i][k] * b[k][j];
    return c;
  }
  function rotX(t) {
    var c = Math.cos(t), s = Math.sin(t);
    return [[1, 0, 0], [0, c, -s], [0, s, c]];
  }
  function rotZ(t) {
    var c = Math.cos(t), s = Math.sin(t);
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
  }
  var FRONT = [[1, 0, 0], [0, 0, 1], [0, -1, 0]];
  var SIDE = [[0, 1, 0], [0, 0, 1], [1, 0, 0]];
  var TOP = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

  // Draws triangles shaded by their normals, farthest first (painter's algorithm), then the
  // overlay; returns the number of triangles drawn and what the overlay reports.
  function render(canvas, R, centre, extent, positions, indices, colorOf, overlay) {
    var ctx = canvas.getContext('2d');
    var w = canvas.width, h = canvas.height;
    var s = 0.48 * Math.min(w, h) / extent;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, w, h);
    function project(p) {
      var x = p[0] - centre[0], y = p[1] - centre[1], z = p[2] - centre[2];
      return [w / 2 + s * (R[0][0] * x + R[0][1] * y + R[0][2] * z),
              h / 2 - s * (R[1][0] * x + R[1][1] * y + R[1][2] * z),
              R[2][0] * x + R[2][1] * y + R[2][2] * z];
    }
    var nv = positions.length / 3;
    var sx = new Float64Array(nv), sy = new Float64Array(nv), sz = new Float64Array(nv);
    for (var i = 0; i < nv; i++) {
      var q = project([positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]]);
      sx[i] = q[0]; sy[i] = q[1]; sz[i] = s * q[2];
    }
    var nt = indices.length / 3;
    var depth = new Float64Array(nt), order = new Uint32Array(nt);
    for (var t = 0; t < nt; t++) {
      depth[t] = sz[indices[3 * t]] + sz[indices[3 * t + 1]] + sz[indices[3 * t + 2]];
      order[t] = t;
    }
    order.sort(function (p, q) { return depth[p] - depth[q]; });
    ctx.lineWidth = 0.6;
    for (var k = 0; k < nt; k++) {
      var f = order[k];
      var a = indices[3 * f], b = indices[3 * f + 1], c = indices[3 * f + 2];
      // view-space normal (screen y points down)
      var ux = sx[b] - sx[a], uy = sy[a] - sy[b], uz = sz[b] - sz[a];
      var vx = sx[c] - sx[a], vy = sy[a] - sy[c], vz = sz[c] - sz[a];
      var nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      var len = Math.sqrt(nx * nx + ny * ny + nz * nz) || 1;
      var shade = 0.35 + 0.65 * Math.abs(nz / len);
      var rgb = colorOf(f);
      var color = 'rgb(' + Math.round(rgb[0] * shade) + ',' + Math.round(rgb[1] * shade) + ',' +
                  Math.round(rgb[2] * shade) + ')';
      ctx.fillStyle = color;
      ctx.strokeStyle = color;
      ctx.beginPath();
      ctx.moveTo(sx[a], sy[a]);
      ctx.lineTo(sx[b], sy[b]);
      ctx.lineTo(sx[c], sy[c]);
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
    }
    var counts = overlay ? overlay(ctx, project, s) : {};
    counts.triangles = nt;
    return counts;
  }

  // what a canvas drew, as data-* attributes; data-draws counts the redraws
  function record(canvas, counts) {
    Object.keys(counts).forEach(function (k) { canvas.dataset[k] = counts[k]; });
    canvas.dataset.draws = Number(canvas.dataset.draws || 0) + 1;
  }

  function line(ctx, p, q) {
    ctx.beginPath();
    ctx.moveTo(p[0], p[1]);
    ctx.lineTo(q[0], q[1]);
    ctx.stroke();
  }
  // An arrow from p to q (screen points), head at q; a ring when it points at the viewer.
  function arrow(ctx, p, q) {
    var dx = q[0] - p[0], dy = q[1] - p[1], len = Math.sqrt(dx * dx + dy * dy);
    if (len < 3) {
      ctx.beginPath();
      ctx.arc(q[0], q[1], 5, 0, 2 * Math.PI);
      ctx.stroke();
      return;
    }
    line(ctx, p, q);
    var ux = dx / len, uy = dy / len, head = Math.min(10, 0.4 * len);
    for (var side = -1; side <= 1; side += 2) {
      var c = Math.cos(0.45), s = side * Math.sin(0.45);
      line(ctx, q, [q[0] - head * (c * ux - s * uy), q[1] - head * (s * ux + c * uy)]);
    }
  }
  // drag to rotate; redraws at most once per frame
  function rotatable(canvas, view, redraw) {
    var last = null, pending = false;
    canvas.addEventListener('pointerdown', function (e) {
      last = [e.clientX, e.clientY];
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointermove', function (e) {
      if (!last) return;
      view.yaw += 0.01 * (e.clientX - last[0]);
      view.pitch = Math.max(-1.57, Math.min(1.57, view.pitch + 0.01 * (e.clientY - last[1])));
      last = [e.clientX, e.clientY];
      if (!pending) {
        pending = true;
        requestAnimationFrame(function () { pending = false; redraw(); });
      }
    });
    function stop() { last = null; }
    canvas.addEventListener('pointerup', stop);
    canvas.addEventListener('pointercancel', stop);
  }
  // the number of pairs of text elements of an SVG whose drawn boxes overlap (labels must
  // not): each box turned by the element's transform, tested by separating axes
  function quad(t) {
    var b = t.getBBox(), m = t.getCTM();
    return [[b.x, b.y], [b.x + b.width, b.y], [b.x + b.width, b.y + b.height],
            [b.x, b.y + b.height]].map(function (p) {
      return [m.a * p[0] + m.c * p[1] + m.e, m.b * p[0] + m.d * p[1] + m.f];
    });
  }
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
  function textOverlaps(svg) {
    var quads = Array.prototype.map.call(svg.querySelectorAll('text'), quad), n = 0;
    for (var i = 0; i < quads.length; i++)
      for (var j = i + 1; j < quads.length; j++) if (!apart(quads[i], quads[j])) n++;
    return n;
  }

  return {mul: mul, rotX: rotX, rotZ: rotZ, FRONT: FRONT, SIDE: SIDE, TOP: TOP, render: render,
          record: record, line: line, arrow: arrow, rotatable: rotatable,
          textOverlaps: textOverlaps};
})();

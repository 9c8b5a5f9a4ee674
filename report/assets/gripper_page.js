(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('gripper-data').textContent);
  var V = GraspView;

  // the parts' triangles in G
  var positions = [], indices = [], contact = [];
  data.parts.forEach(function (p) {
    var m = data.meshes[p[0]], v = m.vertices, base = positions.length / 3;
    for (var k = 0; k < v.length; k += 3) {
      var x = v[k], y = v[k + 1], z = v[k + 2];
      positions.push(p[2] * x + p[3] * y + p[4] * z + p[5], p[6] * x + p[7] * y + p[8] * z + p[9],
                     p[10] * x + p[11] * y + p[12] * z + p[13]);
    }
    for (var t = 0; t < m.triangles.length; t++) indices.push(base + m.triangles[t]);
    for (var f = 0; f < m.triangles.length / 3; f++) contact.push(p[1]);
  });
  function color(f) { return contact[f] ? [238, 150, 60] : [96, 108, 136]; }
  var extent = data.extent || 0.1;

  // the axes of G at its origin
  function axes(ctx, project) {
    var o = project([0, 0, 0]), colors = ['#d62728', '#2ca02c', '#1f77b4'];
    for (var k = 0; k < 3; k++) {
      var p = [0, 0, 0];
      p[k] = 0.35 * extent;
      ctx.strokeStyle = colors[k];
      ctx.lineWidth = 2;
      V.arrow(ctx, o, project(p));
    }
    return {parts: data.parts.length};
  }
  function draw(canvas, R) {
    V.record(canvas, V.render(canvas, R, data.centre, extent, positions, indices, color, axes));
  }
  var view = {yaw: -0.6, pitch: 0.45};
  function rotation() { return V.mul(V.rotX(view.pitch), V.mul(V.FRONT, V.rotZ(view.yaw))); }
  var main = document.getElementById('view-3d');
  draw(main, rotation());
  draw(document.getElementById('view-front'), V.FRONT);
  draw(document.getElementById('view-side'), V.SIDE);
  draw(document.getElementById('view-top'), V.TOP);
  V.rotatable(main, view, function () { draw(main, rotation()); });

  document.getElementById('title').textContent = data.name;
  document.getElementById('summary').textContent =
      data.kind + ' gripper, ' + data.configuration + '; ' + data.parts.length + ' parts, ' +
      indices.length / 3 + ' triangles drawn.';
  document.getElementById('notes').textContent = data.notes;
  document.body.dataset.ready = '1';
})();

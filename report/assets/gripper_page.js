(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('gripper-data').textContent);
  var S3 = Scene3d;

  // the parts' meshes in G, contact links orange
  var scene = S3.scene(), triangles = 0;
  data.parts.forEach(function (p) {
    var m = data.meshes[p[0]], v = m.vertices, positions = [];
    for (var k = 0; k < v.length; k += 3) {
      var x = v[k], y = v[k + 1], z = v[k + 2];
      positions.push(p[2] * x + p[3] * y + p[4] * z + p[5], p[6] * x + p[7] * y + p[8] * z + p[9],
                     p[10] * x + p[11] * y + p[12] * z + p[13]);
    }
    scene.add(S3.mesh(positions, m.triangles, p[1] ? 0xee963c : 0x606c88, 1));
    triangles += m.triangles.length / 3;
  });
  var extent = data.extent || 0.1;
  // the axes of G at its origin
  scene.add(S3.axes([0, 0, 0], 0.35 * extent));

  var frame = {centre: data.centre, extent: extent};
  var views = [
    new S3.View(document.getElementById('view-3d'), scene, S3.ORBIT,
                {centre: data.centre, extent: extent, orbit: true, fill: true}),
    new S3.View(document.getElementById('view-front'), scene, S3.FRONT, frame),
    new S3.View(document.getElementById('view-side'), scene, S3.SIDE, frame),
    new S3.View(document.getElementById('view-top'), scene, S3.TOP, frame)];
  views.forEach(function (view) {
    view.onRender = function () {
      S3.record(view.canvas, {triangles: triangles, parts: data.parts.length});
    };
    view.render();
  });

  document.getElementById('title').textContent = data.name;
  document.getElementById('summary').textContent =
      data.kind + ' gripper, ' + data.configuration + '; ' + data.parts.length + ' parts, ' +
      triangles + ' triangles drawn.';
  document.getElementById('notes').textContent = data.notes;
  document.body.dataset.ready = '1';
})();

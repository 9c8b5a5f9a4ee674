(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('report-data').textContent);
  var SVG_NS = 'http://www.w3.org/2000/svg';
  var selected = 0;

  // ---- formatting
  function fmt(v) {
    if (v === null || v === undefined) return 'n/a';
    if (typeof v === 'boolean') return v ? 'yes' : 'no';
    if (typeof v === 'string') return v;
    if (v === 0) return '0';
    var a = Math.abs(v);
    return a >= 1e5 || a < 1e-3 ? v.toExponential(3) : String(Number(v.toPrecision(4)));
  }
  function fmtVec(v) {
    return '[' + v.map(function (x) { return x === null ? 'n/a' : x.toFixed(4); }).join(', ') + ']';
  }
  function svgEl(name, attrs, parent) {
    var el = document.createElementNS(SVG_NS, name);
    Object.keys(attrs).forEach(function (k) { el.setAttribute(k, attrs[k]); });
    if (parent) parent.appendChild(el);
    return el;
  }
  function svgText(parent, x, y, text, anchor) {
    var t = svgEl('text', {x: x, y: y, 'text-anchor': anchor || 'middle'}, parent);
    t.textContent = text;
    return t;
  }

  // ---- 3-D views (scene3d.js, three.js)
  var S3 = Scene3d;
  function at(list, k) { return [list[3 * k], list[3 * k + 1], list[3 * k + 2]]; }
  function add(p, v, t) { return [p[0] + t * v[0], p[1] + t * v[1], p[2] + t * v[2]]; }

  // ---- the object views
  var mesh = data.mesh;
  var rMax = data.r_max || 1;
  var extent = rMax;
  data.grasps.forEach(function (g) {
    var pts = [];
    if (g.outline) {
      g.outline.boxes.forEach(function (b) { for (var k = 0; k < 8; k++) pts.push(at(b, k)); });
      g.outline.segments.forEach(function (s) { pts.push(at(s, 0), at(s, 1)); });
      g.outline.spheres.forEach(function (s) { pts.push(at(s, 0)); });
    }
    if (g.arrow) pts.push(g.arrow[0]);
    pts.forEach(function (p) {
      var d = Math.hypot(p[0] - data.centroid[0], p[1] - data.centroid[1], p[2] - data.centroid[2]);
      extent = Math.max(extent, d);
    });
  });
  var gripperMeshes = data.gripper_meshes || [];
  var objectTriangles = mesh.triangles.length / 3;
  var COLORS = {object: 0xbec6d7, gripper: 0x606c88, contactLink: 0xee963c, outline: 0xd62728,
                other: 0x8c8c8c, contact: 0x2ca02c, approach: 0x1f77b4, worst: 0x9467bd,
                obstacle: 0xa0522d, support: 0x8fbc8f};

  // a grasp's gripper: its parts' meshes ([mesh, contact, X_OP 3 x 4] each) in O
  function gripperParts(g, faint) {
    var group = new THREE.Group();
    (g.parts || []).forEach(function (p) {
      var m = gripperMeshes[p[0]], v = m.vertices, positions = [];
      for (var k = 0; k < v.length; k += 3) {
        var x = v[k], y = v[k + 1], z = v[k + 2];
        positions.push(p[2] * x + p[3] * y + p[4] * z + p[5], p[6] * x + p[7] * y + p[8] * z + p[9],
                       p[10] * x + p[11] * y + p[12] * z + p[13]);
      }
      var color = faint ? COLORS.other : p[1] ? COLORS.contactLink : COLORS.gripper;
      group.add(S3.mesh(positions, m.triangles, color, faint ? 0.22 : 1));
    });
    return group;
  }
  // a grasp's gripper outline: box edges, segment axes, sphere rings
  function gripperOutline(g, color, opacity) {
    var pts = [];
    g.outline.boxes.forEach(function (b) {
      for (var a = 0; a < 8; a++)
        for (var bit = 1; bit < 8; bit <<= 1)
          if (!(a & bit)) pts.push(at(b, a), at(b, a | bit));
    });
    g.outline.segments.forEach(function (s) { pts.push(at(s, 0), at(s, 1)); });
    g.outline.spheres.forEach(function (s) {
      var c = at(s, 0), r = s[3];
      for (var k = 0; k < 24; k++) {
        for (var axis = 0; axis < 3; axis++) {
          var t0 = 2 * Math.PI * k / 24, t1 = 2 * Math.PI * (k + 1) / 24;
          var p0 = c.slice(), p1 = c.slice(), u = (axis + 1) % 3, w = (axis + 2) % 3;
          p0[u] += r * Math.cos(t0); p0[w] += r * Math.sin(t0);
          p1[u] += r * Math.cos(t1); p1[w] += r * Math.sin(t1);
          pts.push(p0, p1);
        }
      }
    });
    return S3.lines(pts, color, opacity);
  }
  var showOthers = document.getElementById('show-others');

  // the scene of the object views: the object, then the grasps (rebuilt on a new choice)
  var objectScene = S3.scene();
  objectScene.add(S3.mesh(mesh.vertices, mesh.triangles, COLORS.object, 1));
  // a scene plan's obstacles, faded, and its support: a faint square of the plane around the
  // object's foot on it
  var sceneCounts = {obstacles: 0, support: 0};
  if (data.scene) {
    data.scene.obstacles.forEach(function (o) {
      objectScene.add(S3.mesh(o.vertices, o.triangles, COLORS.obstacle, 0.25));
      sceneCounts.obstacles++;
    });
    var plane = data.scene.support;
    if (plane) {
      var n = [plane[0], plane[1], plane[2]], c = data.centroid;
      var foot = add(c, n, plane[3] - (n[0] * c[0] + n[1] * c[1] + n[2] * c[2]));
      var t = new THREE.Vector3(Math.abs(n[0]) < 0.9 ? 1 : 0, Math.abs(n[0]) < 0.9 ? 0 : 1, 0);
      var u = new THREE.Vector3(n[0], n[1], n[2]).cross(t).normalize();
      var v = new THREE.Vector3(n[0], n[1], n[2]).cross(u);
      var r = 3 * extent, square = [];
      [[-1, -1], [1, -1], [1, 1], [-1, 1]].forEach(function (k) {
        square.push(foot[0] + r * (k[0] * u.x + k[1] * v.x), foot[1] + r * (k[0] * u.y + k[1] * v.y),
                    foot[2] + r * (k[0] * u.z + k[1] * v.z));
      });
      objectScene.add(S3.mesh(square, [0, 1, 2, 0, 2, 3], COLORS.support, 0.2));
      sceneCounts.support = 1;
    }
  }
  var graspGroup = null, counts = null;
  function buildGrasps() {
    if (graspGroup) {
      objectScene.remove(graspGroup);
      S3.dispose(graspGroup);
    }
    graspGroup = new THREE.Group();
    counts = {grasps: 0, contacts: 0, worst: 0, triangles: objectTriangles, gripperTriangles: 0,
              selected: selected, obstacles: sceneCounts.obstacles, support: sceneCounts.support};
    // the other top grasps: faint, on demand
    data.grasps.forEach(function (g, i) {
      if (i === selected || !g.outline || !showOthers.checked) return;
      var other = g.parts && g.parts.length ? gripperParts(g, true) :
                                               gripperOutline(g, COLORS.other, 0.35);
      other.userData.pick = i;
      graspGroup.add(other);
      counts.grasps++;
    });
    var g = data.grasps[selected];
    var highlighted = new THREE.Group();
    highlighted.userData.pick = selected;
    graspGroup.add(highlighted);
    if (g.outline) {
      // its meshes when it has parts, else its outline in red
      if (g.parts && g.parts.length) {
        var parts = gripperParts(g, false);
        counts.gripperTriangles = S3.triangles(parts);
        highlighted.add(parts);
      } else {
        highlighted.add(gripperOutline(g, COLORS.outline, 1));
      }
      counts.grasps++;
      highlighted.add(S3.onTop(S3.arrow(g.arrow[0], g.arrow[1], COLORS.approach, 0.15 * rMax)));
    } else {
      counts.grasps = data.grasps.length;  // contact sets: the contacts are the grasp
    }
    // the highlighted grasp's contacts with their inward normals
    g.contacts.forEach(function (c) {
      highlighted.add(S3.onTop(S3.sphere(c[0], 0.05 * rMax, COLORS.contact)));
      highlighted.add(S3.onTop(S3.arrow(c[0], add(c[0], c[1], 0.3 * rMax), COLORS.contact,
                                        0.1 * rMax)));
      counts.contacts++;
    });
    // the worst-case disturbance of the best grasp: a force along u pushing at the vertex
    if (data.worst) {
      graspGroup.add(S3.onTop(S3.arrow(add(data.worst.point, data.worst.direction, -0.7 * rMax),
                                       data.worst.point, COLORS.worst, 0.15 * rMax)));
      graspGroup.add(S3.onTop(S3.sphere(data.worst.point, 0.04 * rMax, COLORS.worst)));
      counts.worst = 1;
    }
    objectScene.add(graspGroup);
  }

  var frame = {centre: data.centroid, extent: extent};
  var mainView = new S3.View(document.getElementById('view-3d'), objectScene, S3.ORBIT,
                             {centre: data.centroid, extent: extent, orbit: true, fill: true});
  var objectViews = [mainView,
    new S3.View(document.getElementById('view-front'), objectScene, S3.FRONT, frame),
    new S3.View(document.getElementById('view-side'), objectScene, S3.SIDE, frame),
    new S3.View(document.getElementById('view-top'), objectScene, S3.TOP, frame)];
  objectViews.forEach(function (view) {
    view.onRender = function () { S3.record(view.canvas, counts); };
  });
  function drawObjectViews() {
    buildGrasps();
    objectViews.forEach(function (view) { view.render(); });
  }
  // where a click on the main view selects another grasp (for tests: data-pick-grasp, -x, -y)
  function recordPick() {
    var d = mainView.canvas.dataset;
    delete d.pickGrasp;
    delete d.pickX;
    delete d.pickY;
    graspGroup.children.some(function (child) {
      var i = child.userData.pick;
      if (i === undefined || i === selected) return false;
      var g = data.grasps[i], candidates = [];
      (g.parts || []).forEach(function (p) { candidates.push([p[5], p[9], p[13]]); });
      g.contacts.forEach(function (c) { candidates.push(c[0]); });
      return candidates.some(function (p) {
        var q = mainView.project(p);
        if (q[0] < 2 || q[1] < 2 || q[0] > mainView.canvas.clientWidth - 2 ||
            q[1] > mainView.canvas.clientHeight - 2 || mainView.pick(q[0], q[1], [graspGroup]) !== i) {
          return false;
        }
        d.pickGrasp = i;
        d.pickX = q[0];
        d.pickY = q[1];
        return true;
      });
    });
  }
  mainView.onRender = function () {
    S3.record(mainView.canvas, counts);
    recordPick();
  };
  // a click on a grasp's gripper or contacts highlights it
  mainView.onClick(function (x, y) {
    var i = mainView.pick(x, y, [graspGroup]);
    if (i !== null && i !== selected) choose(i);
  });
  showOthers.addEventListener('change', drawObjectViews);

  // ---- the grasp selector and the table
  var gf = data.grip_force;
  var select = document.getElementById('grasp-select');
  data.grasps.forEach(function (g, i) {
    var option = document.createElement('option');
    option.value = i;
    option.textContent = '#' + g.rank + ' (score ' + fmt(g.score) + ')' + (i === 0 ? ', best' : '');
    select.appendChild(option);
  });
  select.addEventListener('change', function () { choose(Number(select.value)); });

  var columns = [
    ['rank', function (g) { return g.rank; }],
    ['score', function (g) { return fmt(g.score); }],
    ['status', function (g) { return fmt(g.metrics.status); }],
    ['force closure', function (g) { return fmt(g.metrics.force_closure); }],
    ['min_radius', function (g) { return g.text.min_radius; }],
    ['min_radius_exact', function (g) { return g.text.min_radius_exact; }],
    ['volume', function (g) { return fmt(g.metrics.volume); }],
    ['epsilon', function (g) { return fmt(g.metrics.epsilon); }],
    ['gws_volume', function (g) { return fmt(g.metrics.gws_volume); }],
    ['hyperplanes', function (g) { return fmt(g.metrics.num_hyperplanes); }],
    ['S closed', function (g) { return fmt(g.metrics.closed); }],
    ['width (m)', function (g) { return fmt(g.width); }],
    ['position (m)', function (g) { return fmtVec(g.position); }],
    ['approach z_G', function (g) { return fmtVec(g.approach); }]];
  if (data.validation) {
    // the simulated grasps' labels
    columns.push(
        ['held', function (g) { return g.validation ? fmt(g.validation.hold_success) : 'n/a'; }],
        ['breaking (N)', function (g) {
          if (!g.validation) return 'n/a';
          if (g.validation.status !== 'ok') return g.validation.status;
          return g.validation.breaking_force === null ? 'no slip' : fmt(g.validation.breaking_force);
        }],
        ['predicted (N)', function (g) { return g.validation ? fmt(g.validation.predicted_force) : 'n/a'; }],
        ['ratio', function (g) { return g.validation ? fmt(g.validation.force_ratio) : 'n/a'; }]);
  }
  var table = document.getElementById('grasp-table');
  var head = document.createElement('tr');
  columns.forEach(function (c) {
    var th = document.createElement('th');
    th.textContent = c[0];
    head.appendChild(th);
  });
  table.tHead.appendChild(head);
  var body = table.tBodies[0];
  data.grasps.forEach(function (g, i) {
    var tr = document.createElement('tr');
    columns.forEach(function (c) {
      var td = document.createElement('td');
      td.textContent = c[1](g);
      tr.appendChild(td);
    });
    tr.addEventListener('click', function () { choose(i); });
    body.appendChild(tr);
  });
  table.dataset.rows = body.rows.length;
  if (gf) document.getElementById('newton-note').textContent = ' (in brackets: newtons at ' + fmt(gf) + ' N)';

  function choose(i) {
    selected = i;
    select.value = String(i);
    table.dataset.selected = i;
    for (var r = 0; r < body.rows.length; r++) body.rows[r].className = r === i ? 'selected' : '';
    var g = data.grasps[i];
    document.getElementById('grasp-info').textContent =
        'min_radius_exact ' + g.text.min_radius_exact + ', width ' + fmt(g.width) + ' m, ' +
        g.contacts.length + ' contacts, approach ' + fmtVec(g.approach);
    drawObjectViews();
  }

  // ---- header and the worst disturbance
  document.getElementById('title').textContent = data.name;
  document.getElementById('summary').textContent =
      'Mesh ' + data.mesh_path + ' (' + mesh.num_triangles + ' triangles); gripper ' + data.gripper +
      (gf ? ' (grip force ' + fmt(gf) + ' N)' : ' (grip force not configured)') + '; ' +
      data.num_grasps + ' grasps ranked by ' + data.score + ', the best ' + data.grasps.length +
      ' drawn' + (data.draw_gripper ? '' : ' (contact sets: no gripper)') +
      (data.scene ? '; in the scene ' + data.scene.file + ' (' + sceneCounts.obstacles +
       ' obstacles, faded' + (sceneCounts.support ? '; its support in green' : '') + ')' : '') + '.';
  document.getElementById('worst-text').textContent = data.worst ?
      'Worst-case disturbance of the best grasp: a force of S = ' + data.worst.text +
      ' along ' + fmtVec(data.worst.direction) + ' at mesh vertex ' + data.worst.vertex + ' ' +
      fmtVec(data.worst.point) + ' (purple arrow).' :
      'The best grasp has no worst-case disturbance point (S is open in every direction or not computed).';

  // ---- S: cross-sections as polar curves
  var sections = data.sections;
  var maxFinite = 0, anyOpen = false;
  sections.forEach(function (sec) {
    sec.radius.forEach(function (r) {
      if (r === null) anyOpen = true; else maxFinite = Math.max(maxFinite, r);
    });
  });
  if (!(maxFinite > 0)) maxFinite = 1;
  var clip = anyOpen ? 1.2 * maxFinite : maxFinite;
  var axisNames = ['x', 'y', 'z'];
  sections.forEach(function (sec) {
    var figure = document.getElementById('section-' + sec.plane);
    var size = 280, c = size / 2, R = 115, scale = R / clip;
    var svg = svgEl('svg', {width: size, height: size, viewBox: '0 0 ' + size + ' ' + size});
    figure.insertBefore(svg, figure.firstChild);
    // the ring labels on the diagonal between the axes, the axis letters past the rings' ends
    for (var k = 1; k <= 4; k++) {
      svgEl('circle', {cx: c, cy: c, r: R * k / 4, 'class': 'grid'}, svg);
      var ring = svgText(svg, c + 0.7071 * R * k / 4 + 2, c - 0.7071 * R * k / 4 - 2,
                         fmt(clip * k / 4), 'start');
      ring.setAttribute('class', 'ring-label');
    }
    svgEl('line', {x1: c - R - 8, y1: c, x2: c + R + 8, y2: c, 'class': 'axis'}, svg);
    svgEl('line', {x1: c, y1: c - R - 8, x2: c, y2: c + R + 8, 'class': 'axis'}, svg);
    svgText(svg, c + R + 12, c + 4, axisNames[sec.axes[0]], 'middle').setAttribute('class', 'axis-label');
    svgText(svg, c, c - R - 12, axisNames[sec.axes[1]], 'middle').setAttribute('class', 'axis-label');
    var n = sec.radius.length, path = '', open = 0, minIndex = -1;
    for (var i = 0; i < n; i++) {
      var r = sec.radius[i];
      var t = 2 * Math.PI * i / n;
      var rr = r === null ? clip : Math.min(r, clip);
      var x = c + scale * rr * Math.cos(t), y = c - scale * rr * Math.sin(t);
      path += (i ? 'L' : 'M') + x.toFixed(2) + ' ' + y.toFixed(2);
      if (r === null) {
        open++;
        svgEl('circle', {cx: x.toFixed(2), cy: y.toFixed(2), r: 1.5, 'class': 'open'}, svg);
      } else if (minIndex < 0 || r < sec.radius[minIndex]) {
        minIndex = i;
      }
    }
    if (n) svgEl('path', {d: path + 'Z', 'class': 'curve'}, svg);
    if (minIndex >= 0) {
      var tm = 2 * Math.PI * minIndex / n, rm = sec.radius[minIndex];
      var mx = c + scale * rm * Math.cos(tm), my = c - scale * rm * Math.sin(tm);
      svgEl('circle', {cx: mx, cy: my, r: 4, 'class': 'minimum'}, svg);
      svgText(svg, c, size - 6, 'min ' + sec.min_text + ' at ' + Math.round(360 * minIndex / n) + '\u00b0');
    }
    svg.dataset.points = n;
    svg.dataset.open = open;
    svg.dataset.overlaps = SvgLabels.textOverlaps(svg);
    svg.dataset.plane = sec.plane;
    svg.classList.add('section');
  });

  // ---- S over the direction set as a closed surface r(u) u (open directions clipped)
  var surface = data.surface;
  var surfaceCanvas = document.getElementById('surface-3d');
  var sPositions = [], sOpen = [], sMax = 0, sMin = Infinity, sMinIndex = -1, sOpenCount = 0;
  var nd = surface.radius.length;
  for (var d = 0; d < nd; d++) {
    var r = surface.radius[d];
    if (r !== null) {
      sMax = Math.max(sMax, r);
      if (r < sMin) { sMin = r; sMinIndex = d; }
    } else {
      sOpenCount++;
    }
  }
  if (!(sMax > 0)) sMax = 1;
  var sClip = sOpenCount ? 1.2 * sMax : sMax;
  for (var e = 0; e < nd; e++) {
    var re = surface.radius[e] === null ? sClip : surface.radius[e];
    sOpen.push(surface.radius[e] === null);
    for (var k2 = 0; k2 < 3; k2++) sPositions.push(re * surface.directions[3 * e + k2]);
  }
  var sTriangles = nd ? surface.triangles : [];
  // coloured by r(u) from blue (small) to red (large); open directions grey
  var sColors = [];
  for (var f = 0; f < nd; f++) {
    if (sOpen[f]) {
      sColors.push(0.78, 0.78, 0.78);
    } else {
      var t = surface.radius[f] / sMax;
      sColors.push((60 + 195 * t) / 255, (110 + 60 * (1 - Math.abs(2 * t - 1))) / 255,
                   (255 - 195 * t) / 255);
    }
  }
  var surfaceScene = S3.scene();
  if (sTriangles.length) surfaceScene.add(S3.coloredMesh(sPositions, sTriangles, sColors));
  surfaceScene.add(S3.axes([0, 0, 0], 1.1 * sClip));
  if (sMinIndex >= 0) {
    surfaceScene.add(S3.sphere([sMin * surface.directions[3 * sMinIndex],
                                sMin * surface.directions[3 * sMinIndex + 1],
                                sMin * surface.directions[3 * sMinIndex + 2]], 0.04 * sClip, 0x000000));
  }
  var surfaceView = new S3.View(surfaceCanvas, surfaceScene, S3.ORBIT,
                                {centre: [0, 0, 0], extent: 1.15 * sClip, orbit: true});
  surfaceView.onRender = function () {
    S3.record(surfaceCanvas, {triangles: sTriangles.length / 3, open: sOpenCount});
  };
  surfaceView.render();
  var sectionOpen = 0;
  sections.forEach(function (sec) { sec.radius.forEach(function (r) { if (r === null) sectionOpen++; }); });
  document.getElementById('surface-note').textContent =
      'S(u) is the smallest disturbance force along u, pushing at an eligible mesh vertex, that ' +
      'the grasp cannot resist, in units of the total grip normal force' +
      (gf ? ' (times ' + fmt(gf) + ' N = newtons)' : '') + '; status ' + surface.status +
      ', minimum over the plan\'s ' + nd + ' directions ' + surface.min_radius_text + ' (black dot). ' +
      'Cross-sections: ' + (sections.length ? sections[0].radius.length : 0) + ' directions per plane, ' +
      'minimum marked red' +
      (sectionOpen ? '; ' + sectionOpen + ' section directions are open (no vertex can be pushed ' +
       'that way: S = +inf), drawn clipped at ' + fmt(clip) + ' (red dots)' : '') +
      (sOpenCount ? '; ' + sOpenCount + ' of the surface\'s directions are open, drawn grey at ' + fmt(sClip) : '') +
      (nd ? '' : '; S is not known for this grasp') + '.';

  // ---- histograms of the scores over every grasp of the object
  var holder = document.getElementById('histograms');
  data.histograms.forEach(function (hist) {
    var values = hist.values.filter(function (v) { return v !== null; });
    var figure = document.createElement('figure');
    var w = 320, h = 170, left = 34, bottom = 140, top = 12, bins = data.bins;
    var svg = svgEl('svg', {width: w, height: h, viewBox: '0 0 ' + w + ' ' + h}, figure);
    var lo = Math.min.apply(null, values), hi = Math.max.apply(null, values);
    if (!values.length) { lo = 0; hi = 1; }
    if (!(hi > lo)) { hi = lo + (Math.abs(lo) || 1) * 1e-3; }
    var counts = new Array(bins).fill(0);
    values.forEach(function (v) { counts[Math.min(bins - 1, Math.floor(bins * (v - lo) / (hi - lo)))]++; });
    var most = Math.max.apply(null, counts) || 1, bw = (w - left - 10) / bins, bars = 0;
    counts.forEach(function (count, b) {
      if (!count) return;
      var bh = (bottom - top) * count / most;
      var rect = svgEl('rect', {x: left + b * bw + 1, y: bottom - bh, width: bw - 2, height: bh, 'class': 'bar'}, svg);
      var title = svgEl('title', {}, rect);
      title.textContent = fmt(lo + b * (hi - lo) / bins) + ' to ' + fmt(lo + (b + 1) * (hi - lo) / bins) + ': ' + count;
      bars++;
    });
    svgEl('line', {x1: left, y1: bottom, x2: w - 10, y2: bottom, 'class': 'axis'}, svg);
    svgEl('line', {x1: left, y1: top, x2: left, y2: bottom, 'class': 'axis'}, svg);
    svgText(svg, left, bottom + 12, fmt(lo), 'start');
    svgText(svg, w - 10, bottom + 12, fmt(hi), 'end');
    svgText(svg, left - 3, top + 8, String(most), 'end');
    svgText(svg, left - 3, bottom, '0', 'end');
    var missing = hist.values.length - values.length;
    if (missing) svgText(svg, (left + w) / 2, h - 4, missing + ' without a finite value');
    svg.dataset.bars = bars;
    svg.dataset.values = values.length;
    svg.dataset.metric = hist.metric;
    svg.classList.add('histogram');
    var caption = document.createElement('figcaption');
    caption.textContent = hist.label + ', ' + values.length + ' grasps';
    figure.appendChild(caption);
    holder.appendChild(figure);
  });

  // ---- physics validation: measured breaking force against the prediction
  if (data.validation) {
    document.getElementById('validation-section').hidden = false;
    var vpoints = data.validation.points;
    var pw = 360, ph = 300, pl = 54, pr = 12, pt = 12, pb = 36;
    var vsvg = svgEl('svg', {width: pw, height: ph, viewBox: '0 0 ' + pw + ' ' + ph});
    var plot = document.getElementById('validation-plot');
    plot.insertBefore(vsvg, plot.firstChild);
    var vmax = 0, ratios = [];
    vpoints.forEach(function (p) {
      // (the push limit only where a push reached it)
      [p.predicted_force, p.breaking_force === null ? p.push_limit : p.breaking_force].forEach(function (v) {
        if (v !== null && isFinite(v)) vmax = Math.max(vmax, v);
      });
      if (p.force_ratio !== null) ratios.push(p.force_ratio);
    });
    if (!(vmax > 0)) vmax = 1;
    vmax *= 1.08;
    function px(v) { return pl + (pw - pl - pr) * v / vmax; }
    function py(v) { return ph - pb - (ph - pb - pt) * v / vmax; }
    svgEl('line', {x1: pl, y1: ph - pb, x2: pw - pr, y2: ph - pb, 'class': 'axis'}, vsvg);
    svgEl('line', {x1: pl, y1: pt, x2: pl, y2: ph - pb, 'class': 'axis'}, vsvg);
    svgEl('line', {x1: px(0), y1: py(0), x2: px(vmax), y2: py(vmax), 'class': 'identity'}, vsvg);
    for (var tk = 0; tk <= 4; tk++) {
      var tv = vmax * tk / 4;
      svgText(vsvg, px(tv), ph - pb + 13, fmt(tv), tk === 4 ? 'end' : 'middle');
      svgText(vsvg, pl - 4, py(tv) + 3, fmt(tv), 'end');
    }
    svgText(vsvg, (pl + pw - pr) / 2, ph - 4, 'predicted (N)');
    svgText(vsvg, 11, (pt + ph - pb) / 2, 'measured (N)').setAttribute(
        'transform', 'rotate(-90 11 ' + (pt + ph - pb) / 2 + ')');
    var drawn = 0, slipped = 0, unslipped = 0;
    vpoints.forEach(function (p) {
      if (p.status !== 'ok' || p.predicted_force === null) return;
      var cls = p.hold_success ? 'held' : 'dropped', mark;
      if (p.breaking_force !== null) {
        mark = svgEl('circle', {cx: px(p.predicted_force), cy: py(p.breaking_force), r: 4, 'class': cls}, vsvg);
        slipped++;
      } else {
        var x = px(p.predicted_force), y = py(p.push_limit !== null ? p.push_limit : vmax / 1.08);
        mark = svgEl('path', {d: 'M' + x + ' ' + (y - 5) + 'L' + (x - 4.5) + ' ' + (y + 3) + 'L' + (x + 4.5) + ' ' + (y + 3) + 'Z', 'class': cls}, vsvg);
        unslipped++;
      }
      svgEl('title', {}, mark).textContent = '#' + p.rank + ': predicted ' + fmt(p.predicted_force) +
          ' N, measured ' + (p.breaking_force === null ? 'no slip' : fmt(p.breaking_force) + ' N') +
          (p.hold_success ? ', held' : ', dropped');
      drawn++;
    });
    vsvg.dataset.points = drawn;
    vsvg.dataset.slipped = slipped;
    vsvg.dataset.unslipped = unslipped;
    vsvg.classList.add('validation');
    ratios.sort(function (a, b) { return a - b; });
    var median = ratios.length ? (ratios.length % 2 ? ratios[(ratios.length - 1) / 2] :
        (ratios[ratios.length / 2 - 1] + ratios[ratios.length / 2]) / 2) : null;
    document.getElementById('validation-note').textContent =
        data.validation.validated + ' of the ' + data.num_grasps + ' grasps simulated; ' +
        data.validation.held + ' held through the lift and shake; ' + slipped +
        ' slipped under the push' + (unslipped ? ', ' + unslipped + ' did not up to the push limit' : '') +
        (median !== null ? '; median measured / predicted ' + fmt(median) : '') +
        ' (the push is at the evaluator\'s worst vertex along its worst direction).';
  }

  choose(0);
  document.body.dataset.ready = '1';
})();

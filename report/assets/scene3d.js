// Shared by the report's 3-D pages: three.js WebGL views (lit, smooth-shaded meshes; orbit, zoom
// and pan with OrbitControls), the shapes they draw, picking by ray casts, and what a view drew
// as data-* attributes of its canvas.
var Scene3d = (function () {
  'use strict';
  var BACKGROUND = 0xffffff;

  function vec(p) { return new THREE.Vector3(p[0], p[1], p[2]); }

  // ---- shapes (in the scene's frame)
  // Per-corner vertex normals: at each corner the mean of the normals of the faces around its
  // vertex (vertices at one position are one) within CREASE of the corner's face, so that
  // curved surfaces are smooth and edges (a box's) stay sharp.
  var CREASE = Math.cos(40 * Math.PI / 180);
  function cornerNormals(positions, indices) {
    var nv = positions.length / 3, nt = indices.length / 3, key = {}, id = new Int32Array(nv);
    for (var v = 0; v < nv; v++) {
      var k = positions[3 * v].toFixed(6) + ' ' + positions[3 * v + 1].toFixed(6) + ' ' +
              positions[3 * v + 2].toFixed(6);
      id[v] = key[k] === undefined ? (key[k] = v) : key[k];
    }
    var faceNormal = new Float64Array(3 * nt), faces = {};
    for (var t = 0; t < nt; t++) {
      var a = 3 * indices[3 * t], b = 3 * indices[3 * t + 1], c = 3 * indices[3 * t + 2];
      var ux = positions[b] - positions[a], uy = positions[b + 1] - positions[a + 1],
          uz = positions[b + 2] - positions[a + 2];
      var vx = positions[c] - positions[a], vy = positions[c + 1] - positions[a + 1],
          vz = positions[c + 2] - positions[a + 2];
      // (area-weighted: the cross product's length is twice the area)
      faceNormal[3 * t] = uy * vz - uz * vy;
      faceNormal[3 * t + 1] = uz * vx - ux * vz;
      faceNormal[3 * t + 2] = ux * vy - uy * vx;
      for (var j = 0; j < 3; j++) {
        var vid = id[indices[3 * t + j]];
        (faces[vid] = faces[vid] || []).push(t);
      }
    }
    function unit(t) {
      var x = faceNormal[3 * t], y = faceNormal[3 * t + 1], z = faceNormal[3 * t + 2];
      var l = Math.sqrt(x * x + y * y + z * z) || 1;
      return [x / l, y / l, z / l];
    }
    var normals = new Float32Array(9 * nt);
    for (var f = 0; f < nt; f++) {
      var own = unit(f);
      for (var corner = 0; corner < 3; corner++) {
        var sum = [0, 0, 0];
        faces[id[indices[3 * f + corner]]].forEach(function (g) {
          var n = unit(g);
          if (n[0] * own[0] + n[1] * own[1] + n[2] * own[2] < CREASE) return;
          for (var i = 0; i < 3; i++) sum[i] += faceNormal[3 * g + i];
        });
        var l = Math.sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]) || 1;
        for (var i = 0; i < 3; i++) normals[9 * f + 3 * corner + i] = sum[i] / l;
      }
    }
    return normals;
  }
  // the per-vertex values (stride `size`) of `values` at each triangle corner
  function corners(values, indices, size) {
    var out = new Float32Array(size * indices.length);
    for (var k = 0; k < indices.length; k++)
      for (var i = 0; i < size; i++) out[size * k + i] = values[size * indices[k] + i];
    return out;
  }
  // a lit, smooth-shaded mesh of flat positions (x y z ...) and triangle indices; with
  // `colors` (r g b in [0, 1] per vertex) coloured per vertex
  function mesh(positions, indices, color, opacity, colors) {
    var geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(corners(positions, indices, 3), 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(cornerNormals(positions, indices), 3));
    var material = new THREE.MeshPhongMaterial({color: color, side: THREE.DoubleSide,
                                                shininess: 40, specular: 0x222222});
    if (colors) {
      geometry.setAttribute('color', new THREE.BufferAttribute(corners(colors, indices, 3), 3));
      material.vertexColors = THREE.VertexColors;
    }
    if (opacity < 1) {
      material.transparent = true;
      material.opacity = opacity;
      material.depthWrite = false;
    }
    var m = new THREE.Mesh(geometry, material);
    m.userData.triangles = indices.length / 3;
    return m;
  }
  function coloredMesh(positions, indices, colors) {
    return mesh(positions, indices, 0xffffff, 1, colors);
  }
  function sphere(centre, radius, color) {
    var m = new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 16, 12),
                           new THREE.MeshPhongMaterial({color: color}));
    m.position.copy(vec(centre));
    return m;
  }
  // an arrow from p to q, its head at q
  function arrow(p, q, color, headLength) {
    var d = vec(q).sub(vec(p)), length = d.length();
    var head = Math.min(headLength, 0.5 * length);
    return new THREE.ArrowHelper(d.normalize(), vec(p), length, color, head, 0.5 * head);
  }
  // line segments: pairs of points
  function lines(points, color, opacity) {
    var flat = [];
    points.forEach(function (p) { flat.push(p[0], p[1], p[2]); });
    var geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    var material = new THREE.LineBasicMaterial({color: color, transparent: opacity < 1,
                                                opacity: opacity});
    return new THREE.LineSegments(geometry, material);
  }
  // the x, y, z axes (red, green, blue) from `origin`
  function axes(origin, length) {
    var group = new THREE.Group(), colors = [0xd62728, 0x2ca02c, 0x1f77b4];
    for (var k = 0; k < 3; k++) {
      var q = origin.slice();
      q[k] += length;
      group.add(arrow(origin, q, colors[k], 0.15 * length));
    }
    return group;
  }
  // drawn over the meshes (no depth test, like an overlay): markers the object would hide
  function onTop(object) {
    object.traverse(function (o) {
      o.renderOrder = 10;
      if (o.material) o.material.depthTest = false;
    });
    return object;
  }
  // frees the GPU buffers of a group's shapes (every view's renderer drops them)
  function dispose(object) {
    object.traverse(function (o) {
      if (o.geometry) o.geometry.dispose();
      if (o.material) o.material.dispose();
    });
  }
  // the triangles of the meshes under `object` made by mesh() and their number of meshes
  function triangles(object) {
    var n = 0;
    object.traverse(function (o) { if (o.userData.triangles) n += o.userData.triangles; });
    return n;
  }

  // ---- a scene with its lights: ambient and a head light moved to each view's camera
  function scene() {
    var s = new THREE.Scene();
    s.background = new THREE.Color(BACKGROUND);
    s.add(new THREE.HemisphereLight(0xffffff, 0x8890a0, 0.55));
    var head = new THREE.DirectionalLight(0xffffff, 0.6);
    s.add(head);
    s.add(head.target);
    s.userData.head = head;
    return s;
  }

  // Directions toward the viewer and up, in the scene's frame: FRONT (x right, z up), SIDE
  // (y right, z up), TOP (x right, y up) and the starting direction of an orbit view.
  var FRONT = {eye: [0, -1, 0], up: [0, 0, 1]};
  var SIDE = {eye: [1, 0, 0], up: [0, 0, 1]};
  var TOP = {eye: [0, 0, 1], up: [0, 1, 0]};
  var ORBIT = {eye: [0.55, -0.75, 0.45], up: [0, 0, 1]};

  // A view of `s` on `canvas`: orthographic along `direction` (FRONT, SIDE, TOP), or with
  // options.orbit a perspective camera the user orbits, zooms (wheel) and pans (right drag).
  // options.centre and options.extent (a radius) frame it; options.fill makes the canvas as
  // wide as its parent (and follows the window's size). Each render records on the canvas
  // data-draws (renders so far), data-meshes, data-rendered-triangles (three.js's count),
  // data-width (CSS pixels), data-pixels, data-nonblank and data-background (pixels read back
  // that differ from the white background, and that are that background).
  function View(canvas, s, direction, options) {
    this.canvas = canvas;
    this.scene = s;
    this.options = options;
    this.size = [canvas.width, canvas.height];
    this.renderer = new THREE.WebGLRenderer({canvas: canvas, antialias: true,
                                             preserveDrawingBuffer: true});
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    var centre = vec(options.centre), extent = options.extent;
    var eye = vec(direction.eye).normalize();
    if (options.orbit) {
      this.camera = new THREE.PerspectiveCamera(35, 1, extent / 100, 100 * extent);
      this.camera.position.copy(centre).addScaledVector(eye, 1.15 * extent / Math.sin(17.5 * Math.PI / 180));
    } else {
      this.half = 1.08 * extent;
      this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, extent / 100, 100 * extent);
      this.camera.position.copy(centre).addScaledVector(eye, 10 * extent);
    }
    this.camera.up.copy(vec(direction.up));
    this.camera.lookAt(centre);
    this.pending = false;
    this.onRender = null;
    var self = this;
    this.fit();
    if (options.orbit) {
      this.controls = new THREE.OrbitControls(this.camera, canvas);
      this.controls.target.copy(centre);
      this.controls.enableKeys = false;  // the arrow keys scroll the page (and every view would pan)
      this.controls.update();
      this.controls.addEventListener('change', function () { self.requestRender(); });
    }
    if (options.fill) {
      window.addEventListener('resize', function () { self.fit(); self.requestRender(); });
    }
  }
  // the canvas's size: its parent's width when filling, else its width and height attributes
  View.prototype.fit = function () {
    var w = this.size[0], h = this.size[1];
    if (this.options.fill) {
      w = Math.max(200, this.canvas.parentElement.clientWidth - 2);
      h = Math.round(Math.min(Math.max(0.6 * w, 320), 720));
    }
    this.renderer.setSize(w, h);
    var aspect = w / h, c = this.camera;
    if (c.isPerspectiveCamera) {
      c.aspect = aspect;
    } else {
      c.left = -this.half * Math.max(1, aspect);
      c.right = this.half * Math.max(1, aspect);
      c.top = this.half / Math.min(1, aspect);
      c.bottom = -c.top;
    }
    c.updateProjectionMatrix();
  };
  View.prototype.render = function () {
    var head = this.scene.userData.head;
    head.position.copy(this.camera.position);
    head.target.position.copy(this.controls ? this.controls.target : vec(this.options.centre));
    head.target.updateMatrixWorld();
    this.renderer.render(this.scene, this.camera);
    var d = this.canvas.dataset, info = this.renderer.info.render;
    d.draws = Number(d.draws || 0) + 1;
    d.renderedTriangles = info.triangles;
    var meshes = 0;
    this.scene.traverseVisible(function (o) { if (o.isMesh) meshes++; });
    d.meshes = meshes;
    var counted = this.nonblank();
    d.background = counted[1];
    d.pixels = counted[2];
    d.width = this.canvas.clientWidth;
    d.nonblank = counted[0];
    if (this.onRender) this.onRender();
  };
  // redraws at most once per frame
  View.prototype.requestRender = function () {
    if (this.pending) return;
    this.pending = true;
    var self = this;
    requestAnimationFrame(function () { self.pending = false; self.render(); });
  };
  // [pixels that differ from the white background, pixels of the background colour, pixels]
  // of the drawing buffer (one never drawn reads back black)
  View.prototype.nonblank = function () {
    var gl = this.renderer.getContext();
    var w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var pixels = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    var n = 0, background = 0;
    for (var i = 0; i < pixels.length; i += 4) {
      var d = 765 - pixels[i] - pixels[i + 1] - pixels[i + 2];
      if (d > 12) n++;
      if (d === 0) background++;
    }
    return [n, background, w * h];
  };
  // a point of the scene in CSS pixels from the canvas's top left corner
  View.prototype.project = function (p) {
    var q = vec(p).project(this.camera), w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    return [Math.round(0.5 * (q.x + 1) * w), Math.round(0.5 * (1 - q.y) * h), q.z];
  };
  // the first object under CSS pixel (x, y) of the canvas among `objects` (and their children)
  // with a userData.pick; null when none
  View.prototype.pick = function (x, y, objects) {
    var ndc = new THREE.Vector2(2 * x / this.canvas.clientWidth - 1,
                                1 - 2 * y / this.canvas.clientHeight);
    var ray = new THREE.Raycaster();
    ray.params.Line.threshold = 0.01 * this.options.extent;
    ray.setFromCamera(ndc, this.camera);
    var hits = ray.intersectObjects(objects, true);
    for (var i = 0; i < hits.length; i++) {
      for (var o = hits[i].object; o; o = o.parent) {
        if (o.userData.pick !== undefined) return o.userData.pick;
      }
    }
    return null;
  };
  // calls f(x, y) on a click of the canvas (not at the end of a drag), CSS pixels of the canvas
  View.prototype.onClick = function (f) {
    var canvas = this.canvas, down = null;
    canvas.addEventListener('pointerdown', function (e) { down = [e.clientX, e.clientY]; });
    canvas.addEventListener('click', function (e) {
      if (down && Math.abs(e.clientX - down[0]) + Math.abs(e.clientY - down[1]) > 4) return;
      var r = canvas.getBoundingClientRect();
      f(e.clientX - r.left - canvas.clientLeft, e.clientY - r.top - canvas.clientTop);
    });
  };

  // what a page drew on a canvas, as data-* attributes
  function record(canvas, counts) {
    Object.keys(counts).forEach(function (k) { canvas.dataset[k] = counts[k]; });
  }

  return {mesh: mesh, coloredMesh: coloredMesh, sphere: sphere, arrow: arrow, lines: lines,
          axes: axes, onTop: onTop, dispose: dispose, triangles: triangles, scene: scene, View: View,
          FRONT: FRONT, SIDE: SIDE, TOP: TOP, ORBIT: ORBIT, record: record};
})();

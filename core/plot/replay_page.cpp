#include "core/plot/replay_page.h"

#include "core/errors.h"
#include "core/text/markup_escape.h"

namespace ringtoss::plot {
namespace {

const char* const kHead = R"RTPAGE(<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>)RTPAGE";

const char* const kStyleAndBody = R"RTPAGE(</title>
<style>
html, body { margin: 0; height: 100%; overflow: hidden; background: #dfe6ee; font: 13px/1.35 system-ui, sans-serif; }
#view { position: absolute; left: 0; right: 0; top: 0; bottom: 58px; }
#view canvas { display: block; }
#panel { position: absolute; top: 8px; right: 8px; max-width: 400px; background: rgba(255,255,255,0.9);
         border-radius: 5px; padding: 7px 10px; box-shadow: 0 1px 4px rgba(0,0,0,0.2); }
#panel h1 { font-size: 14px; margin: 0 0 4px 0; }
#panel table { border-collapse: collapse; }
#panel td { padding: 0 6px 0 0; vertical-align: top; }
#panel td:first-child { color: #555; white-space: nowrap; }
#notes { color: #8a4b00; margin-top: 4px; }
#toggles { position: absolute; top: 8px; left: 8px; background: rgba(255,255,255,0.9); border-radius: 5px;
           padding: 5px 8px; box-shadow: 0 1px 4px rgba(0,0,0,0.2); }
#toggles label { display: block; }
#help { color: #666; font-size: 11px; margin-top: 3px; }
#bar { position: absolute; left: 0; right: 0; bottom: 0; height: 58px; background: #1d232b; color: #e8e8e8;
       display: flex; align-items: center; gap: 8px; padding: 0 10px; box-sizing: border-box; }
#bar button, #bar select { background: #2f3945; color: #eee; border: 1px solid #4a5663; border-radius: 4px;
                           height: 28px; }
#play { width: 40px; }
#time { font-variant-numeric: tabular-nums; width: 210px; white-space: nowrap; }
#track { flex: 1; height: 42px; position: relative; cursor: pointer; }
#track canvas { width: 100%; height: 100%; display: block; }
#error { position: absolute; top: 40%; left: 10%; right: 10%; background: #fff0f0; color: #900; padding: 12px;
         border: 1px solid #c00; display: none; }
</style>
</head>
<body>
<div id="view"></div>
<div id="toggles">
<label><input type="checkbox" id="showContacts" checked> contacts and forces</label>
<label><input type="checkbox" id="showFlights" checked> planned (blue) and simulated (orange) flight</label>
<div id="help">drag: orbit &middot; right-drag or shift-drag: pan &middot; wheel: zoom &middot; double-click: reset view<br>
space: play/pause &middot; &larr; &rarr;: step</div>
</div>
<div id="panel"><h1 id="heading"></h1><table id="figures"></table><div id="fps"></div><div id="notes"></div></div>
<div id="bar">
<button id="play" title="play / pause (space)">&#9654;</button>
<select id="speed" title="playback speed">
<option value="0.05">0.05x</option><option value="0.1">0.1x</option><option value="0.25">0.25x</option>
<option value="0.5">0.5x</option><option value="1" selected>1x</option><option value="2">2x</option>
</select>
<span id="time"></span>
<div id="track"><canvas id="timeline"></canvas></div>
</div>
<div id="error"></div>
<script>
)RTPAGE";

// After the library: the data, then the page's code.
const char* const kDataStart = "\n</script>\n<script>\nwindow.RINGTOSS_DATA = ";

const char* const kCode = R"RTPAGE(;
</script>
<script>
(function () {
  'use strict';
  const D = window.RINGTOSS_DATA;
  const $ = (id) => document.getElementById(id);
  function fail(message) {
    window.ringtossError = String(message);
    const e = $('error');
    e.textContent = 'replay error: ' + message;
    e.style.display = 'block';
  }
  window.addEventListener('error', (ev) => fail(ev.message));

  // --- Renderer, scene, camera (z up, as the world) ---
  const view = $('view');
  // Software WebGL (SwiftShader: headless or no GPU) cannot afford multisampling at 30 fps.
  function softwareWebGl() {
    const gl = document.createElement('canvas').getContext('webgl');
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    return !!info && /swiftshader|llvmpipe|software/i.test(gl.getParameter(info.UNMASKED_RENDERER_WEBGL));
  }
  const software = softwareWebGl();
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: !software });
  } catch (e) {
    fail('WebGL is not available: ' + e.message);
    return;
  }
  // Software WebGL also plays at 3/4 resolution (full resolution whenever paused).
  function pixelRatio() { return software && playing ? 0.75 : window.devicePixelRatio || 1; }
  let playing = false;
  renderer.setPixelRatio(pixelRatio());
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe6ee);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 60);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x7a8694, 0.8));
  const sun = new THREE.DirectionalLight(0xffffff, 0.65);
  sun.position.set(2.0, -3.0, 5.0);
  scene.add(sun);

  const THROWN_COLOR = [0.13, 0.72, 0.24];  // the test looks for this green

  function poseMatrix(a, i) {
    const m = new THREE.Matrix4();
    m.compose(new THREE.Vector3(a[i], a[i + 1], a[i + 2]),
              new THREE.Quaternion(a[i + 3], a[i + 4], a[i + 5], a[i + 6]), new THREE.Vector3(1, 1, 1));
    return m;
  }
  function material(c) {
    return new THREE.MeshLambertMaterial({ color: new THREE.Color(c[0], c[1], c[2]),
                                           transparent: c[3] < 1, opacity: c[3] });
  }
  // A primitive in its own frame; cylinders and capsules along z (three's run along y).
  function shapeObject(s) {
    const group = new THREE.Group();
    const mat = material(s.color);
    if (s.type === 'box') {
      group.add(new THREE.Mesh(new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]), mat));
    } else if (s.type === 'sphere') {
      group.add(new THREE.Mesh(new THREE.SphereGeometry(s.radius, 20, 14), mat));
    } else if (s.type === 'cylinder' || s.type === 'capsule') {
      const g = new THREE.CylinderGeometry(s.radius, s.radius, s.length, 28);
      g.rotateX(Math.PI / 2);
      group.add(new THREE.Mesh(g, mat));
      if (s.type === 'capsule') {
        for (const z of [-s.length / 2, s.length / 2]) {
          const cap = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 20, 14), mat);
          cap.position.set(0, 0, z);
          group.add(cap);
        }
      }
    }
    group.matrixAutoUpdate = false;
    group.matrix.copy(poseMatrix(s.pose, 0));
    return group;
  }
  function placed(object, pose) {
    object.matrixAutoUpdate = false;
    object.matrix.copy(poseMatrix(pose, 0));
    scene.add(object);
    return object;
  }

  // --- The static scene ---
  const S = D.scene;
  if (S.ground.enabled) {
    // Unlit: the ground fills most of the view, and lighting it costs software WebGL a third
    // of its frame rate.
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(8, 8), new THREE.MeshBasicMaterial({ color: 0xcdd3da }));
    ground.position.set(0, 0, S.ground.z - 0.0005);
    scene.add(ground);
    const grid = new THREE.GridHelper(8, 40, 0x8d97a2, 0xb3bbc4);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(0, 0, S.ground.z);
    scene.add(grid);
  }
  placed(new THREE.Mesh(new THREE.BoxGeometry(S.platform.size[0], S.platform.size[1], S.platform.size[2]),
                        material([0.66, 0.56, 0.43, 1])), S.platform.pose);
  function torus(color) {
    return new THREE.Mesh(new THREE.TorusGeometry(S.ring.R, S.ring.r, 20, 56), material(color));
  }
  function peg(color) {
    const g = new THREE.CylinderGeometry(S.peg.radius, S.peg.radius, S.peg.length, 32);
    g.rotateX(Math.PI / 2);
    return new THREE.Mesh(g, material(color));
  }
  const thrownIsRing = D.thrown === 'ring';
  if (thrownIsRing) {
    placed(peg([0.42, 0.3, 0.2, 1]), S.peg.pose);
  } else {
    placed(torus([0.2, 0.4, 0.75, 1]), S.ring.pose);
  }
  const thrown = thrownIsRing ? torus(THROWN_COLOR.concat([1])) : peg(THROWN_COLOR.concat([1]));
  thrown.matrixAutoUpdate = false;
  scene.add(thrown);

  // --- The robot: a group per link, posed by forward kinematics of each frame's q ---
  const R = D.robot;
  const linkGroups = R.links.map((link) => {
    const g = new THREE.Group();
    g.matrixAutoUpdate = false;
    for (const s of link.shapes) g.add(shapeObject(s));
    scene.add(g);
    return g;
  });
  const base = poseMatrix(R.base, 0);
  const jointOrigins = R.joints.map((j) => poseMatrix(j.origin, 0));
  const linkPoses = R.links.map(() => new THREE.Matrix4());
  const motion = new THREE.Matrix4();
  function forwardKinematics(q) {
    linkPoses[0].copy(base);
    R.joints.forEach((j, k) => {
      const X = linkPoses[j.child].copy(linkPoses[j.parent]).multiply(jointOrigins[k]);
      if (j.type === 'revolute') {
        motion.makeRotationAxis(new THREE.Vector3(j.axis[0], j.axis[1], j.axis[2]).normalize(), q[j.qi]);
        X.multiply(motion);
      } else if (j.type === 'prismatic') {
        motion.makeTranslation(j.axis[0] * q[j.qi], j.axis[1] * q[j.qi], j.axis[2] * q[j.qi]);
        X.multiply(motion);
      }
    });
    linkPoses.forEach((X, i) => { linkGroups[i].matrix.copy(X); linkGroups[i].matrixWorldNeedsUpdate = true; });
  }

  // --- Flights ---
  function polyline(flat, color) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(flat), 3));
    const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color: color }));
    scene.add(line);
    return line;
  }
  const flights = [];
  if (D.lines.planned.length >= 6) flights.push(polyline(D.lines.planned, 0x1f5fd6));
  if (D.lines.simulated.length >= 6) flights.push(polyline(D.lines.simulated, 0xff7f0e));

  // --- Contacts: a point and a force arrow each (length grows with the log of the force) ---
  const contactPool = [];
  const contactGroup = new THREE.Group();
  scene.add(contactGroup);
  const pointGeometry = new THREE.SphereGeometry(0.006, 10, 8);
  const pointMaterial = new THREE.MeshBasicMaterial({ color: 0xd62728 });
  function contactMarker(i) {
    while (contactPool.length <= i) {
      const dot = new THREE.Mesh(pointGeometry, pointMaterial);
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, 0xd62728, 0.02, 0.012);
      contactGroup.add(dot);
      contactGroup.add(arrow);
      contactPool.push({ dot: dot, arrow: arrow });
    }
    return contactPool[i];
  }

  // --- Frames ---
  const F = D.frames;
  const nq = F.nq;
  const q = new Float64Array(nq);
  const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  const pa = new THREE.Vector3(), pb = new THREE.Vector3(), one = new THREE.Vector3(1, 1, 1);
  let current = 0;  // plan time shown
  function frameIndex(t) {
    let lo = 0, hi = F.count - 1;
    if (t <= F.t[0]) return 0;
    if (t >= F.t[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (F.t[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }
  function show(t) {
    current = Math.min(Math.max(t, F.t[0]), F.t[F.count - 1]);
    const i = frameIndex(current);
    const j = Math.min(i + 1, F.count - 1);
    const a = j > i ? (current - F.t[i]) / (F.t[j] - F.t[i]) : 0;
    for (let k = 0; k < nq; ++k) q[k] = F.q[i * nq + k] * (1 - a) + F.q[j * nq + k] * a;
    forwardKinematics(q);
    const P = F.pose;
    pa.set(P[7 * i], P[7 * i + 1], P[7 * i + 2]);
    pb.set(P[7 * j], P[7 * j + 1], P[7 * j + 2]);
    qa.set(P[7 * i + 3], P[7 * i + 4], P[7 * i + 5], P[7 * i + 6]);
    qb.set(P[7 * j + 3], P[7 * j + 4], P[7 * j + 5], P[7 * j + 6]);
    pa.lerp(pb, a);
    qa.slerp(qb, a);
    thrown.matrix.compose(pa, qa, one);
    thrown.matrixWorldNeedsUpdate = true;
    // Contacts of the nearer frame.
    const c = a < 0.5 ? i : j;
    const C = F.contacts;
    const first = C.start[c], last = C.start[c + 1];
    contactPool.forEach((m) => { m.dot.visible = false; m.arrow.visible = false; });
    if ($('showContacts').checked) {
      for (let k = first; k < last; ++k) {
        const m = contactMarker(k - first);
        const p = new THREE.Vector3(C.p[3 * k], C.p[3 * k + 1], C.p[3 * k + 2]);
        const f = new THREE.Vector3(C.f[3 * k], C.f[3 * k + 1], C.f[3 * k + 2]);
        m.dot.position.copy(p);
        m.dot.visible = true;
        const N = f.length();
        if (N > 1e-4) {
          m.arrow.position.copy(p);
          m.arrow.setDirection(f.normalize());
          m.arrow.setLength(0.03 * Math.log10(1 + N / 0.001), 0.015, 0.009);
          m.arrow.visible = true;
        }
      }
    }
    flights.forEach((l) => { l.visible = $('showFlights').checked; });
    $('time').textContent = 't = ' + current.toFixed(3) + ' s  ' + phaseAt(current);
    drawTimeline();
    renderer.render(scene, camera);
  }

  // --- Timeline: the plan's segments, the release instant, the cursor ---
  const TL = D.timeline;
  const segmentColors = ['#4e79a7', '#59a14f', '#9c755f', '#f28e2b', '#76b7b2', '#edc948', '#e15759', '#b07aa1', '#ff9da7', '#bab0ac'];
  function phaseAt(t) {
    for (const s of TL.segments) if (t >= s[1] && t < s[2]) return s[0];
    return t >= TL.segments[TL.segments.length - 1][2] ? 'after the plan' : '';
  }
  const timeline = $('timeline');
  function drawTimeline() {
    const w = timeline.clientWidth, h = timeline.clientHeight;
    const ratio = window.devicePixelRatio || 1;
    if (timeline.width !== Math.round(w * ratio)) { timeline.width = Math.round(w * ratio); timeline.height = Math.round(h * ratio); }
    const g = timeline.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, w, h);
    const end = TL.end > 0 ? TL.end : 1;
    const x = (t) => (t / end) * w;
    g.font = '10px system-ui, sans-serif';
    TL.segments.forEach((s, k) => {
      g.fillStyle = segmentColors[k % segmentColors.length];
      const x0 = x(s[1]), x1 = Math.max(x(s[2]), x0 + 1);
      g.fillRect(x0, 4, x1 - x0, 16);
      g.fillStyle = '#111';
      if (x1 - x0 > g.measureText(s[0]).width + 4) g.fillText(s[0], x0 + 2, 16);
    });
    g.fillStyle = '#3a4552';
    g.fillRect(0, 26, w, 6);
    g.fillStyle = '#8fa3b8';
    g.fillRect(0, 26, x(current), 6);
    g.strokeStyle = '#ff4040';
    g.lineWidth = 2;
    g.beginPath(); g.moveTo(x(TL.release), 0); g.lineTo(x(TL.release), h); g.stroke();
    g.fillStyle = '#ffffff';
    g.fillRect(x(current) - 1.5, 0, 3, h);
  }
  function timeFromEvent(ev) {
    const r = timeline.getBoundingClientRect();
    return Math.min(Math.max((ev.clientX - r.left) / r.width, 0), 1) * TL.end;
  }
  let scrubbing = false;
  timeline.addEventListener('pointerdown', (ev) => { scrubbing = true; pause(); show(timeFromEvent(ev)); timeline.setPointerCapture(ev.pointerId); });
  timeline.addEventListener('pointermove', (ev) => { if (scrubbing) show(timeFromEvent(ev)); });
  timeline.addEventListener('pointerup', () => { scrubbing = false; });

  // --- Orbit camera (spherical about a target, z up) ---
  const orbit = {};
  function resetView() {
    const t = D.camera.target, p = D.camera.position;
    orbit.target = new THREE.Vector3(t[0], t[1], t[2]);
    const o = new THREE.Vector3(p[0], p[1], p[2]).sub(orbit.target);
    orbit.radius = o.length();
    orbit.azimuth = Math.atan2(o.y, o.x);
    orbit.elevation = Math.asin(o.z / orbit.radius);
    applyOrbit();
  }
  function applyOrbit() {
    const ce = Math.cos(orbit.elevation);
    camera.position.set(orbit.target.x + orbit.radius * ce * Math.cos(orbit.azimuth),
                        orbit.target.y + orbit.radius * ce * Math.sin(orbit.azimuth),
                        orbit.target.z + orbit.radius * Math.sin(orbit.elevation));
    camera.lookAt(orbit.target);
    camera.updateMatrixWorld();
  }
  let drag = null;
  const canvas = renderer.domElement;
  canvas.addEventListener('contextmenu', (ev) => ev.preventDefault());
  canvas.addEventListener('pointerdown', (ev) => {
    drag = { x: ev.clientX, y: ev.clientY, pan: ev.button === 2 || ev.shiftKey };
    canvas.setPointerCapture(ev.pointerId);
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (!drag) return;
    const dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
    drag.x = ev.clientX; drag.y = ev.clientY;
    if (drag.pan) {
      const scale = orbit.radius * 0.0015;
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
      const up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
      orbit.target.addScaledVector(right, -dx * scale).addScaledVector(up, dy * scale);
    } else {
      orbit.azimuth -= dx * 0.006;
      orbit.elevation = Math.min(Math.max(orbit.elevation + dy * 0.006, -1.45), 1.45);
    }
    applyOrbit();
    show(current);
  });
  canvas.addEventListener('pointerup', () => { drag = null; });
  canvas.addEventListener('wheel', (ev) => {
    ev.preventDefault();
    orbit.radius = Math.min(Math.max(orbit.radius * Math.exp(ev.deltaY * 0.001), 0.1), 30);
    applyOrbit();
    show(current);
  }, { passive: false });
  canvas.addEventListener('dblclick', () => { resetView(); show(current); });

  // --- Play, pause, speed; frame-rate measurement ---
  let lastStamp = null;
  const fps = { frames: 0, since: null, value: null };
  function play() {
    if (current >= TL.end) current = 0;
    playing = true; lastStamp = null; fps.frames = 0; fps.since = null;
    $('play').innerHTML = '&#10074;&#10074;';
    resize();
  }
  function pause() {
    const was = playing;
    playing = false;
    $('play').innerHTML = '&#9654;';
    if (was) resize();
  }
  $('play').addEventListener('click', () => (playing ? pause() : play()));
  $('showContacts').addEventListener('change', () => show(current));
  $('showFlights').addEventListener('change', () => show(current));
  window.addEventListener('keydown', (ev) => {
    if (ev.key === ' ') { ev.preventDefault(); playing ? pause() : play(); }
    const i = frameIndex(current);
    if (ev.key === 'ArrowRight') { pause(); show(F.t[Math.min(i + 1, F.count - 1)]); }
    if (ev.key === 'ArrowLeft') { pause(); show(F.t[Math.max(F.t[i] < current ? i : i - 1, 0)]); }
  });
  function tick(stamp) {
    if (playing) {
      if (lastStamp !== null) current += ((stamp - lastStamp) / 1000) * Number($('speed').value);
      lastStamp = stamp;
      if (fps.since === null) fps.since = stamp;
      ++fps.frames;
      if (stamp - fps.since >= 1000) {
        fps.value = (1000 * (fps.frames - 1)) / (stamp - fps.since);
        $('fps').textContent = 'rendering: ' + fps.value.toFixed(1) + ' frames per second' +
                               (software ? ' (software WebGL: no antialiasing, 3/4 resolution while playing)' : '');
        fps.frames = 1; fps.since = stamp;
      }
      if (current >= TL.end) { current = TL.end; pause(); }
      show(current);
    }
    requestAnimationFrame(tick);
  }

  function resize() {
    const w = view.clientWidth, h = view.clientHeight;
    renderer.setPixelRatio(pixelRatio());
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    show(current);
  }
  window.addEventListener('resize', resize);

  // --- The corner: title, the report's figures, notes ---
  $('heading').textContent = D.title;
  for (const [key, value] of D.figures) {
    const row = document.createElement('tr');
    const k = document.createElement('td'); k.textContent = key;
    const v = document.createElement('td'); v.textContent = value;
    row.appendChild(k); row.appendChild(v);
    $('figures').appendChild(row);
  }
  $('notes').textContent = D.notes.map((n) => 'note: ' + n).join('\n');

  // --- For tests and scripts ---
  function worldOf(v) { return [v.x, v.y, v.z]; }
  window.ringtoss = {
    data: D,
    seek(t) { pause(); show(t); return current; },
    play: play,
    pause: pause,
    project(p) {
      const v = new THREE.Vector3(p[0], p[1], p[2]).project(camera);
      const r = canvas.getBoundingClientRect();
      return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height, depth: v.z };
    },
    thrownPosition() { return worldOf(new THREE.Vector3().setFromMatrixPosition(thrown.matrix)); },
    thrownPoints() {
      const points = [];
      if (thrownIsRing) {
        for (let k = 0; k < 16; ++k) {
          const a = (2 * Math.PI * k) / 16;
          points.push(worldOf(new THREE.Vector3(S.ring.R * Math.cos(a), S.ring.R * Math.sin(a), 0).applyMatrix4(thrown.matrix)));
        }
      } else {
        for (let k = -3; k <= 3; ++k) {
          points.push(worldOf(new THREE.Vector3(0, 0, (k / 8) * S.peg.length).applyMatrix4(thrown.matrix)));
        }
      }
      return points;
    },
    linkPosition(name) {
      const i = R.links.findIndex((l) => l.name === name);
      return i < 0 ? null : worldOf(new THREE.Vector3().setFromMatrixPosition(linkPoses[i]));
    },
    measureFps(ms) {
      return new Promise((resolve) => {
        let frames = 0, start = null;
        current = 0;
        play();
        function count(stamp) {
          if (start === null) start = stamp;
          ++frames;
          if (stamp - start < ms) { requestAnimationFrame(count); return; }
          pause();
          resolve((1000 * (frames - 1)) / (stamp - start));
        }
        requestAnimationFrame(count);
      });
    },
  };

  resetView();
  resize();
  show(0);
  requestAnimationFrame(tick);
  window.ringtossReady = true;
})();
</script>
</body>
</html>
)RTPAGE";

}  // namespace

std::string ReplayPageHtml(const std::string& title, const std::string& three_js, const std::string& data_json) {
  // Inside <script>, only "</script" would end the library early.
  if (three_js.find("</script") != std::string::npos || three_js.find("</SCRIPT") != std::string::npos) {
    throw InputError("the three.js text contains </script> and cannot be inlined");
  }
  std::string html;
  html.reserve(three_js.size() + data_json.size() + 32 * 1024);
  html += kHead;
  html += EscapeMarkup(title);
  html += kStyleAndBody;
  html += three_js;
  html += kDataStart;
  html += data_json;
  html += kCode;
  return html;
}

}  // namespace ringtoss::plot

#include "output/player_assets.h"

#include <algorithm>
#include <string>
#include <vector>

#include "output/render_common.h"

namespace centibug::output_detail {

std::string_view PlayerCss() {
  return R"CSS(
* { box-sizing: border-box; }
html, body { margin: 0; height: 100%; font: 13px/1.35 system-ui, -apple-system, "Segoe UI",
  Helvetica, Arial, sans-serif; color: #222; background: #f4f4f4; }
#app { display: flex; height: 100vh; }
#view { flex: 1 1 auto; position: relative; min-width: 200px; background: #fff;
  border-right: 1px solid #ccc; overflow: hidden; }
#canvas { position: absolute; left: 0; top: 0; cursor: grab; }
#canvas.dragging { cursor: grabbing; }
#zoombar { position: absolute; left: 8px; top: 8px; display: flex; gap: 3px;
  background: #ffffffd0; padding: 3px; border: 1px solid #ccc; border-radius: 4px; }
#zoombar button, #zoombar select { font-size: 12px; padding: 2px 6px; }
#zoombar button.on { background: #1f6feb; color: #fff; border-color: #1f6feb; }
#inset-box { position: absolute; right: 8px; bottom: 8px; border: 1px solid #555;
  background: #fff; box-shadow: 0 1px 4px #0004; }
#inset-box.hidden { display: none; }
#inset { display: block; }
#inset-label { position: absolute; left: 0; top: 0; font-size: 11px; padding: 1px 4px;
  background: #ffffffd8; color: #333; border-bottom-right-radius: 3px; }
#tooltip { position: absolute; pointer-events: none; background: #222e; color: #fff;
  font-size: 12px; padding: 2px 6px; border-radius: 3px; white-space: nowrap; display: none; }
#side { flex: 0 0 330px; padding: 8px 10px; overflow-y: auto; }
h1 { font-size: 15px; margin: 0 0 1px; word-break: break-word; }
#subtitle { color: #666; margin-bottom: 6px; word-break: break-word; font-size: 12px; }
.controls { display: flex; gap: 4px; align-items: center; margin-bottom: 4px; }
.controls button { min-width: 34px; padding: 3px 6px; }
#play { min-width: 64px; }
#scrub { width: 100%; margin: 2px 0 6px; }
table { border-collapse: collapse; width: 100%; }
td { padding: 0 4px; vertical-align: top; }
td:first-child { color: #555; white-space: nowrap; width: 38%; }
td:last-child { font-variant-numeric: tabular-nums; word-break: break-word; }
details { margin: 6px 0; border-top: 1px solid #ddd; padding-top: 3px; }
summary { font-size: 12px; text-transform: uppercase; color: #555; font-weight: bold;
  cursor: pointer; }
.legend { display: grid; grid-template-columns: 1fr 1fr; column-gap: 6px; font-size: 12px; }
.legend label, .legend div.item { display: flex; align-items: center; gap: 4px;
  white-space: nowrap; overflow: hidden; text-overflow: ellipsis; min-height: 18px; }
.legend input { margin: 0; }
.legend .nobox { display: inline-block; width: 13px; }
.legend svg { flex: 0 0 22px; }
#find-row { display: flex; gap: 4px; align-items: center; margin: 6px 0 2px; font-size: 12px; }
#find-id { width: 70px; }
#find-msg { color: #555; font-size: 12px; min-height: 16px; }
a.obstacle { color: #1f6feb; cursor: pointer; text-decoration: underline; }
.hint { color: #777; font-size: 11px; margin: 4px 0 0; }
.outcome-reached { color: #1b7f2a; font-weight: bold; }
.outcome-other { color: #b00020; font-weight: bold; }
)CSS";
}

std::string_view PlayerErrorScript() {
  return R"JS(
(function () {
  'use strict';
  // Every script error and console.error goes into <html data-errors="N"> (and the
  // messages into data-error-messages), so that a headless browser can read them back
  // with --dump-dom. This runs before the player's script, so it sees that one fail too.
  var root = document.documentElement, errors = [];
  window.centibugErrors = errors;
  root.setAttribute('data-errors', '0');
  function record(message) {
    errors.push(String(message));
    root.setAttribute('data-errors', String(errors.length));
    root.setAttribute('data-error-messages', errors.join(' | ').slice(0, 4000));
  }
  window.addEventListener('error', function (e) {
    record('error: ' + (e.message || e.type) + ' at line ' + (e.lineno || 0));
  }, true);
  window.addEventListener('unhandledrejection', function (e) {
    record('unhandled rejection: ' + (e.reason && e.reason.message ? e.reason.message : e.reason));
  });
  var original = console.error;
  console.error = function () {
    record('console.error: ' + Array.prototype.map.call(arguments, String).join(' '));
    return original.apply(console, arguments);
  };
})();
)JS";
}

namespace {

/// A legend symbol: a small inline SVG (22 x 14 px; inline SVG needs no namespace in HTML).
std::string Symbol(std::string_view kind, std::string_view colour, std::string_view stroke) {
  const std::string c(colour);
  const std::string s = stroke.empty() ? std::string("#0006") : std::string(stroke);
  std::string body;
  if (kind == "box") {
    body = "<rect x=\"3\" y=\"2\" width=\"16\" height=\"10\" fill=\"" + c + "\" stroke=\"" + s +
           "\"/>";
  } else if (kind == "rake") {
    body =
        "<rect x=\"4\" y=\"4\" width=\"14\" height=\"6\" fill=\"" + c + "\" stroke=\"" + s + "\"/>";
  } else if (kind == "disc") {
    body = "<circle cx=\"11\" cy=\"7\" r=\"5\" fill=\"" + c + "\" stroke=\"" + s +
           "\" stroke-width=\"1.2\"/>";
  } else if (kind == "dot") {
    body = "<circle cx=\"11\" cy=\"7\" r=\"3.5\" fill=\"" + c + "\" stroke=\"#fff\"/>";
  } else if (kind == "square") {
    body = "<rect x=\"7\" y=\"3\" width=\"8\" height=\"8\" fill=\"" + c + "\"/>";
  } else if (kind == "line") {
    body = "<line x1=\"1\" y1=\"7\" x2=\"21\" y2=\"7\" stroke=\"" + c + "\" stroke-width=\"2\"/>";
  } else if (kind == "dashed") {
    body = "<line x1=\"1\" y1=\"7\" x2=\"21\" y2=\"7\" stroke=\"" + c +
           "\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"/>";
  } else if (kind == "ring") {
    body = "<circle cx=\"11\" cy=\"7\" r=\"5.5\" fill=\"none\" stroke=\"" + c + "\"/>";
  } else if (kind == "dashring") {
    body = "<circle cx=\"11\" cy=\"7\" r=\"5.5\" fill=\"none\" stroke=\"" + c +
           "\" stroke-width=\"1.5\" stroke-dasharray=\"3 2\"/>";
  } else if (kind == "cross") {
    body = "<path d=\"M6 2 L16 12 M6 12 L16 2\" stroke=\"" + c + "\" stroke-width=\"2\"/>";
  } else if (kind == "diamond") {
    body = "<path d=\"M11 1 L17 7 L11 13 L5 7 Z\" fill=\"" + c + "\" stroke=\"#fff\"/>";
  } else if (kind == "rays") {
    body = "<path d=\"M2 12 L20 2 M2 12 L21 8 M2 12 L14 1\" stroke=\"" + c + "\"/>";
  } else if (kind == "arrow") {
    body = "<path d=\"M2 10 L14 5\" stroke=\"" + c +
           "\" stroke-width=\"1.5\"/>"
           "<path d=\"M20 3 L13 2.5 L15 8 Z\" fill=\"" +
           c + "\"/>";
  } else if (kind == "id") {
    body = "<text x=\"11\" y=\"11\" font-size=\"11\" text-anchor=\"middle\" fill=\"" + c +
           "\">22</text>";
  }
  return "<svg width=\"22\" height=\"14\" viewBox=\"0 0 22 14\" aria-hidden=\"true\">" + body +
         "</svg>";
}

/// The legend: one entry per symbol; those with a layer have its show-LAYER checkbox.
std::string Legend() {
  struct Item {
    std::string_view layer, kind, colour, stroke, text;
  };
  using P = Palette;
  const Item items[] = {
      {"", "box", P::kStaticFill, P::kStaticStroke, "static obstacle"},
      {"", "box", P::kMovingFill, P::kMovingStroke, "moving obstacle"},
      {"trails", "arrow", P::kVelocity, "", "velocity, trail"},
      {"ids", "id", "#000", "", "obstacle ids"},
      {"", "disc", P::kStart, P::kStartStroke, "start"},
      {"", "disc", P::kStartGoal, P::kGoalStroke, "goal"},
      {"", "rake", P::kHeadFill, P::kHeadStroke, "head rake"},
      {"", "rake", P::kRakeFill, P::kRakeStroke, "rake"},
      {"virtual", "ring", P::kVirtualCircle, "", "virtual circles"},
      {"path", "line", P::kPath, "", "path"},
      {"dmin", "dashed", P::kDmin, "", "d_min line to goal"},
      {"scan", "rays", P::kScan, "", "scan rays"},
      {"open", "dot", P::kOpenPoint, "", "open points"},
      {"subgoals", "square", P::kSubGoal, "", "sub-goals"},
      {"critical", "diamond", P::kCritical, "", "critical point"},
      {"critical", "cross", P::kTarget, "", "target"},  // one toggle with the critical point
      {"vobst", "dashring", P::kVirtualObstacle, "", "virtual obstacles"},
      {"", "cross", P::kCollision, "", "collision"},
  };
  std::string out;
  std::vector<std::string_view> seen;
  for (const Item& item : items) {
    const std::string symbol = Symbol(item.kind, item.colour, item.stroke) + std::string(item.text);
    const bool first =
        !item.layer.empty() && std::find(seen.begin(), seen.end(), item.layer) == seen.end();
    if (first) {
      seen.push_back(item.layer);
      // The arrow and the trail say what they measure on hover.
      const std::string title = item.layer == "trails"
                                    ? " title=\"arrow: where it is 1 s later; trail: the last 3 s\""
                                    : "";
      out += "<label" + title + "><input type=\"checkbox\" id=\"show-" + std::string(item.layer) +
             "\" checked>" + symbol + "</label>";
    } else if (!item.layer.empty()) {
      out += "<label for=\"show-" + std::string(item.layer) + "\"><span class=\"nobox\"></span>" +
             symbol + "</label>";
    } else {
      out += "<div class=\"item\"><span class=\"nobox\"></span>" + symbol + "</div>";
    }
  }
  return out;
}

}  // namespace

std::string PlayerBody() {
  std::string body(PlayerBodyTemplate());
  const std::string placeholder = "@LEGEND@";
  body.replace(body.find(placeholder), placeholder.size(), Legend());
  return body;
}

std::string_view PlayerBodyTemplate() {
  return R"HTML(
<div id="app">
  <div id="view">
    <canvas id="canvas"></canvas>
    <div id="zoombar">
      <button id="zoom-in" title="Zoom in (+)">+</button>
      <button id="zoom-out" title="Zoom out (-)">&minus;</button>
      <button id="fit" title="Fit the world to the window (0, double-click)">Fit</button>
      <button id="zoom-robot" title="Zoom onto the robot and follow it (R)">Robot</button>
      <button id="follow" title="Keep the robot in the middle (F)">Follow</button>
      <select id="inset-mode" title="The inset in the corner">
        <option value="auto" selected>inset: auto</option>
        <option value="robot">inset: robot</option>
        <option value="overview">inset: overview</option>
        <option value="off">inset: off</option>
      </select>
    </div>
    <div id="inset-box"><canvas id="inset"></canvas><div id="inset-label"></div></div>
    <div id="tooltip"></div>
  </div>
  <aside id="side">
    <h1 id="title"></h1>
    <div id="subtitle"></div>
    <div class="controls">
      <button id="back" title="Step back (Left arrow)">&#9664;|</button>
      <button id="play" title="Play / pause (Space)">Play</button>
      <button id="fwd" title="Step forward (Right arrow)">|&#9654;</button>
      <select id="speed" title="Playback speed">
        <option value="0.5">0.5x</option>
        <option value="1" selected>1x</option>
        <option value="2">2x</option>
        <option value="4">4x</option>
        <option value="8">8x</option>
      </select>
    </div>
    <input type="range" id="scrub" min="0" max="0" value="0" step="1">
    <table id="state"></table>
    <details id="legend-box" open><summary>Legend and layers</summary>
      <div class="legend" id="legend">@LEGEND@</div>
      <div id="find-row"><label for="find-id">Find obstacle</label>
        <input type="number" id="find-id" min="-1000000" step="1" placeholder="id">
        <button id="find">Show</button></div>
      <div id="find-msg"></div>
    </details>
    <details id="result-box" open><summary>Result</summary>
      <table id="result"></table>
    </details>
    <p class="hint">Space: play / pause &middot; arrows: step &middot; wheel, + / &minus;: zoom
      &middot; drag: pan &middot; F: follow &middot; R: robot &middot; 0: fit &middot; hover:
      obstacle id</p>
  </aside>
</div>
)HTML";
}

std::string_view PlayerScript() {
  return R"JS(
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('run-data').textContent);
  const C = data.colors;
  const frames = data.frames;
  const path = data.path;
  const canvas = document.getElementById('canvas');
  const insetCanvas = document.getElementById('inset');
  const $ = (id) => document.getElementById(id);
  const root = document.documentElement;

  // The view being drawn: centre [m], scale [px/m], size [px]. sx / sy / ctx follow `V`.
  const view = { cx: 0, cy: 0, scale: 1, W: 1, H: 1, fitted: false };
  const insetView = { cx: 0, cy: 0, scale: 1, W: 1, H: 1 };
  let V = view, ctx = canvas.getContext('2d');
  let dpr = 1;
  let index = 0, playing = false, playTime = 0, lastTick = null;
  let follow = false, insetMode = 'auto', highlight = null, hover = null;
  const caches = {};
  const endTime = frames.length ? frames[frames.length - 1].t : 0;
  const TRAIL_S = 3.0;   // trail length of moving obstacles [s]
  const ARROW_S = 1.0;   // a velocity arrow ends where the obstacle will be in this many seconds

  // Scans may be recorded only every few steps: show the latest one at or before a frame.
  const lastScan = [];
  (function () {
    let last = -1;
    frames.forEach((f, i) => { if (f.scan) last = i; lastScan.push(last); });
  })();

  // Tracks of the moving obstacles by id, [t, x, y] per frame they exist in (for trails).
  const tracks = {};
  frames.forEach((f) => (f.mo || []).forEach((m) => {
    if (!m.c) return;
    (tracks[m.id] = tracks[m.id] || []).push([f.t, m.c[0], m.c[1]]);
  }));
  const movingIds = Object.keys(tracks).map(Number).sort((a, b) => a - b);

  // Bounding boxes of the static shapes, to skip those off screen and to find them by id.
  function boxOf(s) {
    if (s.circle) return [s.circle[0] - s.circle[2], s.circle[1] - s.circle[2], s.circle[0] + s.circle[2], s.circle[1] + s.circle[2]];
    const b = [Infinity, Infinity, -Infinity, -Infinity];
    s.poly.forEach((p) => { b[0] = Math.min(b[0], p[0]); b[1] = Math.min(b[1], p[1]); b[2] = Math.max(b[2], p[0]); b[3] = Math.max(b[3], p[1]); });
    return b;
  }
  data.static.forEach((s) => { s.box = boxOf(s); });

  // The chain's size, for the robot inset and the Robot button: head to tail plus a virtual
  // circle on either end [m].
  const chainSpan = (function () {
    const r = frames.length ? frames[0].r : [];
    let span = 0;
    r.forEach((p) => { span = Math.max(span, Math.hypot(p[0] - r[0][0], p[1] - r[0][1])); });
    return span + 2 * data.robot.virtual_radius + data.robot.length;
  })();

  const overlayIds = ['scan', 'open', 'subgoals', 'critical', 'dmin', 'virtual', 'vobst', 'path', 'trails', 'ids'];
  const show = {};

  function num(v, digits) {
    return (v === null || v === undefined || !isFinite(v)) ? '\u2013' : Number(v).toFixed(digits);
  }
  function esc(s) {
    return String(s).replace(/[&<>"']/g, (ch) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[ch]);
  }
  function sx(x) { return V.W / 2 + (x - V.cx) * V.scale; }
  function sy(y) { return V.H / 2 - (y - V.cy) * V.scale; }
  function wx(px) { return V.cx + (px - V.W / 2) / V.scale; }
  function wy(py) { return V.cy - (py - V.H / 2) / V.scale; }
  function visibleBox(v) {
    return [v.cx - v.W / 2 / v.scale, v.cy - v.H / 2 / v.scale, v.cx + v.W / 2 / v.scale, v.cy + v.H / 2 / v.scale];
  }
  function overlaps(a, b) { return a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]; }

  function fitScale(v) {
    const b = data.bounds;
    const bw = Math.max(b[2] - b[0], 1e-6), bh = Math.max(b[3] - b[1], 1e-6);
    return Math.min(v.W / bw, v.H / bh) * 0.96;
  }
  function fit() {
    const b = data.bounds;
    view.scale = fitScale(view);
    view.cx = (b[0] + b[2]) / 2;
    view.cy = (b[1] + b[3]) / 2;
    view.fitted = true;
    setFollow(false);
  }
  // The scale at which the chain spans about a third of the smaller side of the window.
  function robotScale() { return Math.min(view.W, view.H) / 3 / Math.max(chainSpan, 1e-6); }
  function zoomBy(k) { view.scale = Math.min(Math.max(view.scale * k, 1e-3), 1e6); draw(); }
  function setFollow(on) {
    follow = on;
    $('follow').classList.toggle('on', follow);
    if (follow) centreOnRobot();
  }
  function headOf(f) { return f && f.r.length ? f.r[0] : null; }
  function centreOnRobot() {
    const f = frames[index], r = f ? f.r : [];
    if (!r.length) return;
    // The middle of the chain, so that the whole robot stays in view.
    let x = 0, y = 0;
    r.forEach((p) => { x += p[0]; y += p[1]; });
    view.cx = x / r.length; view.cy = y / r.length;
  }

  function resize() {
    const box = canvas.parentElement.getBoundingClientRect();
    dpr = window.devicePixelRatio || 1;
    view.W = Math.max(1, box.width);
    view.H = Math.max(1, box.height);
    canvas.width = Math.round(view.W * dpr);
    canvas.height = Math.round(view.H * dpr);
    canvas.style.width = view.W + 'px';
    canvas.style.height = view.H + 'px';
    const side = Math.round(Math.max(120, Math.min(260, 0.3 * Math.min(view.W, view.H))));
    insetView.W = side; insetView.H = side;
    insetCanvas.width = Math.round(side * dpr);
    insetCanvas.height = Math.round(side * dpr);
    insetCanvas.style.width = side + 'px';
    insetCanvas.style.height = side + 'px';
    if (!view.fitted) fit();
    draw();
  }

  function shapePath(c, s) {
    c.beginPath();
    if (s.poly) {
      s.poly.forEach((p, i) => { if (i === 0) c.moveTo(sx(p[0]), sy(p[1])); else c.lineTo(sx(p[0]), sy(p[1])); });
      c.closePath();
    } else if (s.circle) {
      c.arc(sx(s.circle[0]), sy(s.circle[1]), Math.max(0.5, s.circle[2] * V.scale), 0, 2 * Math.PI);
    }
  }

  // Static obstacles and grid cells change only with the view: drawn once per view and
  // target, only what is on screen.
  function staticLayer(target) {
    const c0 = target === 'main' ? canvas : insetCanvas;
    const key = [c0.width, c0.height, V.cx, V.cy, V.scale].join(',');
    const cached = caches[target];
    if (cached && cached.key === key) return cached.layer;
    const layer = (cached && cached.layer) || document.createElement('canvas');
    layer.width = c0.width;
    layer.height = c0.height;
    const c = layer.getContext('2d');
    c.setTransform(1, 0, 0, 1, 0, 0);
    c.clearRect(0, 0, layer.width, layer.height);
    c.setTransform(dpr, 0, 0, dpr, 0, 0);
    const vis = visibleBox(V);
    c.fillStyle = C.static_fill;
    // Edges snapped to device pixels: neighbouring cells then share an edge without seams.
    const snap = (v) => Math.round(v * dpr) / dpr;
    data.grid.forEach((r) => {
      if (!overlaps(r, vis)) return;
      const x0 = snap(sx(r[0])), y0 = snap(sy(r[3]));
      c.fillRect(x0, y0, snap(sx(r[2])) - x0, snap(sy(r[1])) - y0);
    });
    c.strokeStyle = C.static_stroke;
    c.lineWidth = 1;
    data.static.forEach((s) => { if (overlaps(s.box, vis)) { shapePath(c, s); c.fill(); c.stroke(); } });
    caches[target] = { key: key, layer: layer };
    return layer;
  }

  function dot(x, y, r, fill, stroke) {
    ctx.beginPath();
    ctx.arc(sx(x), sy(y), r, 0, 2 * Math.PI);
    ctx.fillStyle = fill;
    ctx.fill();
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 1.2; ctx.stroke(); }
  }
  function cross(x, y, size, colour) {
    const px = sx(x), py = sy(y);
    ctx.beginPath();
    ctx.moveTo(px - size, py - size); ctx.lineTo(px + size, py + size);
    ctx.moveTo(px - size, py + size); ctx.lineTo(px + size, py - size);
    ctx.strokeStyle = colour;
    ctx.lineWidth = 2;
    ctx.stroke();
  }
  function diamond(x, y, size, colour) {
    const px = sx(x), py = sy(y);
    ctx.beginPath();
    ctx.moveTo(px, py - size); ctx.lineTo(px + size, py); ctx.lineTo(px, py + size); ctx.lineTo(px - size, py);
    ctx.closePath();
    ctx.fillStyle = colour;
    ctx.fill();
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 1;
    ctx.stroke();
  }
  // Text with a white halo, readable on any background.
  function label(text, px, py, colour, align) {
    ctx.font = '12px sans-serif';
    ctx.textAlign = align || 'left';
    ctx.textBaseline = 'middle';
    ctx.lineWidth = 3;
    ctx.strokeStyle = '#ffffffe0';
    ctx.strokeText(text, px, py);
    ctx.fillStyle = colour;
    ctx.fillText(text, px, py);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'alphabetic';
  }
  function arrow(x0, y0, x1, y1, colour) {
    const len = Math.hypot(x1 - x0, y1 - y0);
    if (len < 2) return;
    const ux = (x1 - x0) / len, uy = (y1 - y0) / len, head = Math.min(8, 0.5 * len + 3);
    ctx.strokeStyle = colour; ctx.fillStyle = colour; ctx.lineWidth = 1.6;
    ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1 - ux * head * 0.8, y1 - uy * head * 0.8); ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - ux * head - uy * head * 0.45, y1 - uy * head + ux * head * 0.45);
    ctx.lineTo(x1 - ux * head + uy * head * 0.45, y1 - uy * head - ux * head * 0.45);
    ctx.closePath(); ctx.fill();
  }

  function drawRake(p, head) {
    const L = data.robot.length / 2, Wd = data.robot.width / 2;
    const c = Math.cos(p[2]), s = Math.sin(p[2]);
    const corners = [[L, Wd], [-L, Wd], [-L, -Wd], [L, -Wd]];
    ctx.beginPath();
    corners.forEach((q, i) => {
      const x = sx(p[0] + c * q[0] - s * q[1]), y = sy(p[1] + s * q[0] + c * q[1]);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    });
    ctx.closePath();
    ctx.fillStyle = head ? C.head_fill : C.rake_fill;
    ctx.strokeStyle = head ? C.head_stroke : C.rake_stroke;
    ctx.lineWidth = 1;
    ctx.fill();
    ctx.stroke();
  }

  // Number of path points with time <= t.
  function pathCount(t) {
    let lo = 0, hi = path.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (path[mid][2] <= t + 1e-9) lo = mid + 1; else hi = mid; }
    return lo;
  }
  // Index of the first track point with time >= t.
  function trackFrom(track, t) {
    let lo = 0, hi = track.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (track[mid][0] < t - 1e-9) lo = mid + 1; else hi = mid; }
    return lo;
  }

  function scaleBar() {
    const target = 100 / V.scale;
    const pow = Math.pow(10, Math.floor(Math.log10(target)));
    const len = [1, 2, 5, 10].map((m) => m * pow).filter((v) => v <= target).pop() || pow;
    const px = len * V.scale, x0 = 14, y0 = V.H - 16;
    ctx.strokeStyle = '#333';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x0, y0 - 4); ctx.lineTo(x0, y0); ctx.lineTo(x0 + px, y0); ctx.lineTo(x0 + px, y0 - 4);
    ctx.stroke();
    label((len >= 1 ? len : len.toPrecision(1)) + ' m', x0 + px + 6, y0 - 2, '#333');
  }

  // One picture of frame `f` into the current target (V, ctx). `main` adds the text that
  // only the big view has room for.
  function drawScene(f, target, main) {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
    ctx.drawImage(staticLayer(target), 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    if (!f) return;

    if (show.trails) {
      ctx.strokeStyle = C.moving_stroke; ctx.lineWidth = 1.5; ctx.setLineDash([3, 3]);
      (f.mo || []).forEach((m) => {
        const track = tracks[m.id];
        if (!track) return;
        ctx.beginPath();
        let started = false;
        for (let i = trackFrom(track, f.t - TRAIL_S); i < track.length && track[i][0] <= f.t + 1e-9; ++i) {
          if (!started) { ctx.moveTo(sx(track[i][1]), sy(track[i][2])); started = true; } else ctx.lineTo(sx(track[i][1]), sy(track[i][2]));
        }
        ctx.stroke();
      });
      ctx.setLineDash([]);
    }
    (f.mo || []).forEach((s) => {
      shapePath(ctx, s);
      ctx.fillStyle = C.moving_fill; ctx.fill();
      ctx.strokeStyle = C.moving_stroke; ctx.lineWidth = 1; ctx.stroke();
    });
    if (show.trails) {
      (f.mo || []).forEach((m) => {
        if (!m.c || !m.v) return;
        const x0 = sx(m.c[0]), y0 = sy(m.c[1]);
        arrow(x0, y0, sx(m.c[0] + m.v[0] * ARROW_S), sy(m.c[1] + m.v[1] * ARROW_S), C.velocity);
      });
    }
    if (highlight !== null) {
      const hs = (f.mo || []).filter((m) => m.id === highlight).concat(data.static.filter((s) => s.id === highlight));
      hs.forEach((s) => { shapePath(ctx, s); ctx.strokeStyle = C.critical; ctx.lineWidth = 3; ctx.stroke(); });
    }
    if (show.vobst && f.vo) {
      ctx.setLineDash([5, 3]);
      ctx.strokeStyle = C.virtual_obstacle; ctx.lineWidth = 1.5;
      f.vo.forEach((v) => { ctx.beginPath(); ctx.arc(sx(v[0]), sy(v[1]), v[2] * V.scale, 0, 2 * Math.PI); ctx.stroke(); });
      ctx.setLineDash([]);
    }
    if (show.scan && lastScan[index] >= 0) {
      const scan = frames[lastScan[index]].scan;
      const stale = lastScan[index] !== index;
      ctx.globalAlpha = stale ? 0.35 : 0.7;
      ctx.strokeStyle = C.scan; ctx.lineWidth = 1;
      ctx.beginPath();
      const ox = sx(scan.o[0]), oy = sy(scan.o[1]);
      scan.h.forEach((h) => { ctx.moveTo(ox, oy); ctx.lineTo(sx(h[0]), sy(h[1])); });
      ctx.stroke();
      ctx.fillStyle = C.scan;
      scan.h.forEach((h) => { ctx.fillRect(sx(h[0]) - 1.5, sy(h[1]) - 1.5, 3, 3); });
      ctx.globalAlpha = 1;
    }
    if (show.path) {
      const n = pathCount(f.t);
      ctx.strokeStyle = C.path; ctx.lineWidth = 1.5; ctx.lineJoin = 'round';
      ctx.beginPath();
      for (let i = 0; i < n; ++i) {
        if (i === 0) ctx.moveTo(sx(path[i][0]), sy(path[i][1])); else ctx.lineTo(sx(path[i][0]), sy(path[i][1]));
      }
      if (f.r.length) ctx.lineTo(sx(f.r[0][0]), sy(f.r[0][1]));
      ctx.stroke();
    }
    if (show.dmin && f.r.length) {
      ctx.setLineDash([6, 4]);
      ctx.strokeStyle = C.dmin; ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(sx(f.r[0][0]), sy(f.r[0][1])); ctx.lineTo(sx(data.goal[0]), sy(data.goal[1]));
      ctx.stroke();
      ctx.setLineDash([]);
      if (main && f.dmin !== undefined && f.dmin !== null) {
        label('d_min = ' + num(f.dmin, 3) + ' m',
          (sx(f.r[0][0]) + sx(data.goal[0])) / 2 + 6, (sy(f.r[0][1]) + sy(data.goal[1])) / 2 - 6, C.dmin);
      }
    }
    const rs = Math.max(5, data.goal_tolerance * V.scale);
    dot(data.start[0], data.start[1], 5, C.start, C.start_stroke);
    dot(data.goal[0], data.goal[1], rs, C.goal, C.goal_stroke);
    if (main) {
      label('start', sx(data.start[0]) + 8, sy(data.start[1]) + 10, C.start_stroke);
      label('goal', sx(data.goal[0]) + rs + 4, sy(data.goal[1]), C.goal_stroke);
    }
    data.collisions.forEach((c) => { if (c.t <= f.t + 1e-9) cross(c.p[0], c.p[1], 6, C.collision); });

    for (let k = f.r.length - 1; k >= 0; --k) {
      const p = f.r[k];
      if (show.virtual) {
        ctx.beginPath();
        ctx.arc(sx(p[0]), sy(p[1]), data.robot.virtual_radius * V.scale, 0, 2 * Math.PI);
        ctx.strokeStyle = C.virtual_circle; ctx.lineWidth = 0.8; ctx.stroke();
      }
      drawRake(p, k === 0);
    }
    if (show.open && f.op) f.op.forEach((p) => dot(p[0], p[1], 3.5, C.open_point, '#fff'));
    if (show.subgoals && f.sg) {
      ctx.fillStyle = C.sub_goal; ctx.strokeStyle = '#fff'; ctx.lineWidth = 1;
      f.sg.forEach((p) => { ctx.fillRect(sx(p[0]) - 4, sy(p[1]) - 4, 8, 8); ctx.strokeRect(sx(p[0]) - 4, sy(p[1]) - 4, 8, 8); });
    }
    if (show.critical) {
      if (f.tg) cross(f.tg[0], f.tg[1], 5, C.target);
      if (f.cp) diamond(f.cp[0], f.cp[1], 6, C.critical);
    }
    if (show.ids) {
      // Moving obstacles always; static ones when few, or when big enough on screen.
      (f.mo || []).forEach((m) => { if (m.c) label(String(m.id), sx(m.c[0]), sy(m.c[1]), '#000', 'center'); });
      if (main) {
        const vis = visibleBox(V);
        const few = data.static.length <= 80;
        data.static.forEach((s) => {
          if (!overlaps(s.box, vis)) return;
          const size = Math.min(s.box[2] - s.box[0], s.box[3] - s.box[1]) * V.scale;
          if (!few && size < 24) return;
          label(String(s.id), sx((s.box[0] + s.box[2]) / 2), sy((s.box[1] + s.box[3]) / 2), '#0b3d0b', 'center');
        });
      }
    }
    if (main) scaleBar();
  }

  function frameOverview(f) {
    // The window's outline in the overview inset.
    const b = visibleBox(view);
    ctx.strokeStyle = '#1f6feb'; ctx.lineWidth = 1.5;
    ctx.strokeRect(sx(b[0]), sy(b[3]), (b[2] - b[0]) * V.scale, (b[3] - b[1]) * V.scale);
    if (f && f.r.length) { ctx.beginPath(); ctx.arc(sx(f.r[0][0]), sy(f.r[0][1]), 6, 0, 2 * Math.PI); ctx.stroke(); }
  }

  function currentInset() {
    if (insetMode !== 'auto') return insetMode;
    // A magnified robot while it is small in the window, else an overview.
    return chainSpan * view.scale < 0.6 * insetView.W ? 'robot' : 'overview';
  }

  function draw() {
    const f = frames[index];
    if (follow) centreOnRobot();
    V = view; ctx = canvas.getContext('2d');
    drawScene(f, 'main', true);

    const mode = currentInset();
    $('inset-box').classList.toggle('hidden', mode === 'off');
    if (mode !== 'off') {
      V = insetView; ctx = insetCanvas.getContext('2d');
      if (mode === 'robot') {
        insetView.scale = 0.8 * insetView.W / Math.max(chainSpan, 1e-6);
        const r = f ? f.r : [];
        if (r.length) {
          let x = 0, y = 0;
          r.forEach((p) => { x += p[0]; y += p[1]; });
          insetView.cx = x / r.length; insetView.cy = y / r.length;
        }
        drawScene(f, 'inset', false);
        $('inset-label').textContent = 'robot \u00d7' + (insetView.scale / view.scale).toPrecision(2);
      } else {
        insetView.scale = fitScale(insetView);
        insetView.cx = (data.bounds[0] + data.bounds[2]) / 2;
        insetView.cy = (data.bounds[1] + data.bounds[3]) / 2;
        drawScene(f, 'inset', false);
        frameOverview(f);
        $('inset-label').textContent = 'overview';
      }
      V = view; ctx = canvas.getContext('2d');
    }
    if (f) updatePanel(f);
    publish(mode);
  }

  // State for tests and scripts: window.centibugPlayer and data-* attributes on <html>.
  function publish(mode) {
    const f = frames[index];
    root.setAttribute('data-ready', '1');
    root.setAttribute('data-frame', String(index));
    root.setAttribute('data-frames', String(frames.length));
    root.setAttribute('data-time', f ? String(f.t) : '0');
    root.setAttribute('data-step', f ? String(f.step) : '0');
    root.setAttribute('data-playing', playing ? '1' : '0');
    root.setAttribute('data-follow', follow ? '1' : '0');
    root.setAttribute('data-scale', String(Math.round(view.scale * 1000) / 1000));
    root.setAttribute('data-inset', mode);
  }

  function row(name, value, cls) {
    return '<tr><td>' + name + '</td><td' + (cls ? ' class="' + cls + '"' : '') + '>' + value + '</td></tr>';
  }

  function updatePanel(f) {
    $('state').innerHTML =
      row('time', num(f.t, 2) + ' s') +
      row('step', f.step + ' (frame ' + (index + 1) + ' / ' + frames.length + ')') +
      row('mode', esc(f.mode || '\u2013')) +
      row('command', esc(f.cmd || '\u2013')) +
      row('d_min', num(f.dmin, 3) + ' m') +
      row('clearance', num(f.clr, 3) + ' m') +
      row('new collisions', f.col === undefined ? '\u2013' : f.col);
    $('scrub').value = index;
    $('play').textContent = playing ? 'Pause' : 'Play';
  }

  function fillStatic() {
    document.title = 'centibug: ' + data.scenario;
    $('title').textContent = data.scenario;
    $('subtitle').textContent = 'planner ' + data.planner + (data.description ? ' \u2013 ' + data.description : '');
    const m = data.metrics;
    const ok = m.outcome === 'reached';
    // "obstacle 22" in the reason becomes a link that shows obstacle 22.
    const reason = m.reason ? esc(m.reason).replace(/obstacle (-?\d+)/g,
      (all, id) => '<a class="obstacle" data-obstacle="' + id + '">' + all + '</a>') : '';
    $('result').innerHTML =
      row('outcome', esc(m.outcome), ok ? 'outcome-reached' : 'outcome-other') +
      (m.reason ? row('reason', reason) : '') +
      row('time cost TC', num(m.time_cost_tc_s, 2) + ' s') +
      row('path length', num(m.head_path_length_m, 3) + ' m') +
      row('sim time', num(m.sim_time_s, 2) + ' s') +
      row('steps', m.steps) +
      row('collisions', m.collisions + (data.collisions.some((c) => !c.self) ? ' (obstacle ' +
        data.collisions.filter((c) => !c.self).map((c) => c.id).filter((id, i, all) => all.indexOf(id) === i)
          .map((id) => '<a class="obstacle" data-obstacle="' + id + '">' + id + '</a>').join(', ') + ')' : '') +
        (data.collisions.some((c) => c.self) ? ' (self: ' + data.collisions.filter((c) => c.self)
          .map((c) => 'rake ' + c.rake + ' / ' + c.other).join(', ') + ')' : '')) +
      row('min clearance', m.min_clearance_m === null ? 'none within 10 m' : num(m.min_clearance_m, 3) + ' m') +
      (data.frame_stride > 1 ? row('frames shown', 'every ' + data.frame_stride + ' of ' + data.total_frames) : '');
    document.querySelectorAll('a.obstacle').forEach((a) => a.addEventListener('click', (e) => {
      e.preventDefault(); findObstacle(Number(a.getAttribute('data-obstacle')));
    }));
    overlayIds.forEach((id) => {
      const box = $('show-' + id);
      show[id] = box.checked;
      box.addEventListener('change', () => { show[id] = box.checked; box.blur(); draw(); });
    });
    $('scrub').max = Math.max(0, frames.length - 1);
  }

  // Centres the view on obstacle `id` and outlines it; a moving one not present now is
  // shown at the nearest frame where it is.
  function findObstacle(id) {
    if (!isFinite(id)) return;
    const msg = $('find-msg');
    highlight = id;
    const st = data.static.find((s) => s.id === id);
    let box = st ? st.box : null, what = 'static obstacle ' + id;
    if (!st && tracks[id]) {
      const track = tracks[id], t = frames[index].t;
      if (!(frames[index].mo || []).some((m) => m.id === id)) {
        const near = track.reduce((a, p) => (Math.abs(p[0] - t) < Math.abs(a[0] - t) ? p : a), track[0]);
        setPlaying(false);
        index = frameAt(near[0]);
      }
      const m = (frames[index].mo || []).find((o) => o.id === id);
      if (m) box = m.circle ? [m.circle[0] - m.circle[2], m.circle[1] - m.circle[2], m.circle[0] + m.circle[2], m.circle[1] + m.circle[2]] : boxOf(m);
      what = 'moving obstacle ' + id + ' (present ' + num(track[0][0], 1) + ' \u2013 ' + num(track[track.length - 1][0], 1) + ' s)';
    }
    if (!box) {
      msg.textContent = id < 0 ? 'obstacle ' + id + ' is a map grid (drawn green)' : 'no obstacle ' + id;
      draw();
      return;
    }
    setFollow(false);
    view.cx = (box[0] + box[2]) / 2; view.cy = (box[1] + box[3]) / 2;
    const size = Math.max(box[2] - box[0], box[3] - box[1], 1e-3);
    view.scale = Math.min(view.scale, 0.5 * Math.min(view.W, view.H) / size);
    view.scale = Math.max(view.scale, Math.min(view.W, view.H) / 8 / size);
    msg.textContent = what + ', outlined';
    draw();
  }

  // Index of the last frame with time <= t.
  function frameAt(t) {
    let lo = 0, hi = frames.length - 1;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (frames[mid].t <= t + 1e-9) lo = mid; else hi = mid - 1; }
    return Math.max(0, lo);
  }

  function setIndex(i) {
    index = Math.max(0, Math.min(frames.length - 1, i));
    playTime = frames.length ? frames[index].t : 0;
    draw();
  }
  function setPlaying(p) {
    playing = p && frames.length > 1;
    if (playing && index >= frames.length - 1) setIndex(0);
    lastTick = null;
    if (playing) requestAnimationFrame(tick);
    draw();
  }
  function tick(now) {
    if (!playing) return;
    if (lastTick !== null) {
      playTime += (now - lastTick) / 1000 * Number($('speed').value);
      const i = frameAt(playTime);
      if (i !== index) { index = i; draw(); }
      if (playTime >= endTime) { playing = false; draw(); return; }
    }
    lastTick = now;
    requestAnimationFrame(tick);
  }

  const blurred = (fn) => (e) => { e.currentTarget.blur(); fn(); };
  $('play').addEventListener('click', blurred(() => setPlaying(!playing)));
  $('back').addEventListener('click', blurred(() => { setPlaying(false); setIndex(index - 1); }));
  $('fwd').addEventListener('click', blurred(() => { setPlaying(false); setIndex(index + 1); }));
  $('fit').addEventListener('click', blurred(() => { fit(); draw(); }));
  $('zoom-in').addEventListener('click', blurred(() => zoomBy(1.5)));
  $('zoom-out').addEventListener('click', blurred(() => zoomBy(1 / 1.5)));
  $('zoom-robot').addEventListener('click', blurred(() => { view.scale = robotScale(); setFollow(true); draw(); }));
  $('follow').addEventListener('click', blurred(() => { setFollow(!follow); draw(); }));
  $('inset-mode').addEventListener('change', (e) => { insetMode = e.currentTarget.value; e.currentTarget.blur(); draw(); });
  $('speed').addEventListener('change', (e) => { e.currentTarget.blur(); });
  $('scrub').addEventListener('input', (e) => { setIndex(Number(e.currentTarget.value)); });
  $('scrub').addEventListener('change', (e) => { e.currentTarget.blur(); });
  $('find').addEventListener('click', blurred(() => findObstacle(Number($('find-id').value))));
  $('find-id').addEventListener('keydown', (e) => { if (e.key === 'Enter') findObstacle(Number(e.currentTarget.value)); });

  document.addEventListener('keydown', (e) => {
    const tag = e.target && e.target.tagName;
    if (tag === 'SELECT' || tag === 'INPUT' && e.target.type !== 'checkbox' && e.target.type !== 'range') return;
    if (e.key === ' ' || e.code === 'Space') { e.preventDefault(); setPlaying(!playing); }
    else if (e.key === 'ArrowLeft') { e.preventDefault(); setPlaying(false); setIndex(index - 1); }
    else if (e.key === 'ArrowRight') { e.preventDefault(); setPlaying(false); setIndex(index + 1); }
    else if (e.key === 'Home') { e.preventDefault(); setPlaying(false); setIndex(0); }
    else if (e.key === 'End') { e.preventDefault(); setPlaying(false); setIndex(frames.length - 1); }
    else if (e.key === '+' || e.key === '=') { zoomBy(1.5); }
    else if (e.key === '-') { zoomBy(1 / 1.5); }
    else if (e.key === '0') { fit(); draw(); }
    else if (e.key === 'f' || e.key === 'F') { setFollow(!follow); draw(); }
    else if (e.key === 'r' || e.key === 'R') { view.scale = robotScale(); setFollow(true); draw(); }
  });

  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    // Following: zoom about the robot; otherwise about the mouse.
    const mx = follow ? view.W / 2 : e.clientX - r.left, my = follow ? view.H / 2 : e.clientY - r.top;
    V = view;
    const x = wx(mx), y = wy(my);
    view.scale = Math.min(Math.max(view.scale * Math.exp(-e.deltaY * 0.0015), 1e-3), 1e6);
    view.cx = x - (mx - view.W / 2) / view.scale;
    view.cy = y + (my - view.H / 2) / view.scale;
    draw();
  }, { passive: false });
  let drag = null;
  canvas.addEventListener('mousedown', (e) => { drag = { x: e.clientX, y: e.clientY }; canvas.classList.add('dragging'); });
  window.addEventListener('mousemove', (e) => {
    if (!drag) return;
    if (follow) setFollow(false);
    view.cx -= (e.clientX - drag.x) / view.scale;
    view.cy += (e.clientY - drag.y) / view.scale;
    drag = { x: e.clientX, y: e.clientY };
    draw();
  });
  window.addEventListener('mouseup', () => { drag = null; canvas.classList.remove('dragging'); });
  canvas.addEventListener('dblclick', () => { fit(); draw(); });
  window.addEventListener('resize', resize);

  // Hover: the obstacle under the mouse, by id (the ids of result.json's reasons).
  function inside(s, x, y) {
    if (s.circle) return Math.hypot(x - s.circle[0], y - s.circle[1]) <= s.circle[2];
    let c = false;
    const p = s.poly;
    for (let i = 0, j = p.length - 1; i < p.length; j = i++) {
      if ((p[i][1] > y) !== (p[j][1] > y) && x < (p[j][0] - p[i][0]) * (y - p[i][1]) / (p[j][1] - p[i][1]) + p[i][0]) c = !c;
    }
    return c;
  }
  canvas.addEventListener('mousemove', (e) => {
    const tip = $('tooltip');
    if (drag) { tip.style.display = 'none'; return; }
    const r = canvas.getBoundingClientRect();
    const mx = e.clientX - r.left, my = e.clientY - r.top;
    V = view;
    const x = wx(mx), y = wy(my), f = frames[index];
    let text = '';
    const m = f && (f.mo || []).find((o) => inside(o, x, y));
    if (m) {
      text = 'moving obstacle ' + m.id + (m.v ? ', ' + num(Math.hypot(m.v[0], m.v[1]), 2) + ' m/s' : '');
    } else {
      const s = data.static.find((o) => x >= o.box[0] && x <= o.box[2] && y >= o.box[1] && y <= o.box[3] && inside(o, x, y));
      if (s) text = 'static obstacle ' + s.id;
      else if (data.grid.some((g) => x >= g[0] && x <= g[2] && y >= g[1] && y <= g[3])) text = 'map grid';
    }
    hover = text;
    tip.style.display = text ? 'block' : 'none';
    tip.textContent = text;
    tip.style.left = (mx + 14) + 'px';
    tip.style.top = (my + 10) + 'px';
  });
  canvas.addEventListener('mouseleave', () => { $('tooltip').style.display = 'none'; hover = null; });

  // The address: "#t=12.5" shows the frame at 12.5 s, paused; more keys, joined with "&":
  // frame=N (frame index), follow=1, zoom=K (K times the fitted scale; with follow=1 K
  // times the robot view), inset=auto|robot|overview|off, obstacle=ID (find it), play=1.
  function applyHash() {
    const hash = (window.location && window.location.hash || '').replace(/^#/, '');
    const q = {};
    hash.split('&').forEach((kv) => { const i = kv.indexOf('='); if (i > 0) q[kv.slice(0, i)] = decodeURIComponent(kv.slice(i + 1)); });
    if (q.inset && ['auto', 'robot', 'overview', 'off'].indexOf(q.inset) >= 0) { insetMode = q.inset; $('inset-mode').value = q.inset; }
    if (q.follow !== undefined) setFollow(q.follow === '1' || q.follow === 'true');
    if (q.zoom !== undefined && isFinite(Number(q.zoom)) && Number(q.zoom) > 0) {
      view.scale = (follow ? robotScale() : fitScale(view)) * Number(q.zoom);
    }
    if (frames.length && q.t !== undefined && isFinite(Number(q.t))) { playing = false; setIndex(frameAt(Number(q.t))); }
    else if (frames.length && q.frame !== undefined && isFinite(Number(q.frame))) { playing = false; setIndex(Math.round(Number(q.frame))); }
    if (q.obstacle !== undefined) findObstacle(Number(q.obstacle));
    if (q.play === '1') setPlaying(true);
    draw();
  }
  window.addEventListener('hashchange', applyHash);

  window.centibugPlayer = {
    version: 1,
    get time() { return frames.length ? frames[index].t : 0; },
    get frame() { return index; },
    get frameCount() { return frames.length; },
    get endTime() { return endTime; },
    get playing() { return playing; },
    get follow() { return follow; },
    get scale() { return view.scale; },
    get inset() { return currentInset(); },
    get hover() { return hover; },
    get errors() { return (window.centibugErrors || []).slice(); },
    seek: (t) => { setPlaying(false); setIndex(frameAt(Number(t))); return index; },
    seekFrame: (i) => { setPlaying(false); setIndex(Number(i)); return index; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setFollow: (on) => { setFollow(!!on); draw(); },
    zoom: (k) => zoomBy(Number(k)),
    fit: () => { fit(); draw(); },
    setInset: (mode) => { insetMode = mode; $('inset-mode').value = mode; draw(); },
    findObstacle: (id) => findObstacle(Number(id)),
    data: data,
  };

  fillStatic();
  resize();
  applyHash();
})();
)JS";
}

}  // namespace centibug::output_detail

// dcquad job report viewer: decodes the embedded meshes, draws them with three.js and fills the
// side panels. Exposes window.dcquadViewer = {ready, counts, modes, mode, setMode(name), error}.
import {
  BufferAttribute, BufferGeometry, Color, DirectionalLight, DoubleSide, Float32BufferAttribute,
  HemisphereLight, LineBasicMaterial, LineSegments, Mesh, MeshLambertMaterial, PerspectiveCamera,
  Points, PointsMaterial, Raycaster, Scene, Sphere, Vector2, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { css, deviation_color, ramp, sj_color, submesh_color, valence_color, kValenceColors } from './colors.js';
import { decode_report } from './decode.js';
import { esc, histograms_panel, stitching_panel, submesh_panel, summary_panel, timings_panel } from './panels.js';

const kModes = ['output', 'input', 'overlay', 'submeshes', 'sj', 'angle', 'fallback', 'wireframe'];
const kModeLabels = {
  output: 'output', input: 'input', overlay: 'overlay', submeshes: 'submeshes', sj: 'scaled Jacobian',
  angle: 'angle deviation', fallback: 'fallback / demoted', wireframe: 'wireframe',
};

const api = { ready: false, error: null, counts: null, modes: kModes, mode: null, setMode: () => false };
window.dcquadViewer = api;

function $(id) {
  return document.getElementById(id);
}

// Output quads as a non-indexed triangle soup (2 triangles per quad) so each quad has its own colour.
function quad_geometry(pos, quads) {
  const nq = quads.length / 4;
  const p = new Float32Array(nq * 18);
  const order = [0, 1, 2, 0, 2, 3];
  for (let f = 0; f < nq; ++f)
    for (let k = 0; k < 6; ++k) {
      const v = quads[4 * f + order[k]];
      p[18 * f + 3 * k] = pos[3 * v];
      p[18 * f + 3 * k + 1] = pos[3 * v + 1];
      p[18 * f + 3 * k + 2] = pos[3 * v + 2];
    }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(p, 3));
  g.setAttribute('color', new BufferAttribute(new Float32Array(nq * 18), 3));
  g.computeVertexNormals();
  return g;
}

function edge_geometry(pos, quads) {
  const nq = quads.length / 4;
  const idx = [];
  for (let f = 0; f < nq; ++f)
    for (let k = 0; k < 4; ++k) {
      const a = quads[4 * f + k], b = quads[4 * f + ((k + 1) % 4)];
      if (a < b) idx.push(a, b);  // each interior edge once (consistently oriented meshes)
    }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(pos, 3));
  g.setIndex(new BufferAttribute(new Uint32Array(idx), 1));
  return g;
}

function set_face_colors(geometry, nq, color_of) {
  const c = geometry.getAttribute('color');
  const a = c.array;
  for (let f = 0; f < nq; ++f) {
    const [r, g, b] = color_of(f);
    for (let k = 0; k < 6; ++k) {
      a[18 * f + 3 * k] = r;
      a[18 * f + 3 * k + 1] = g;
      a[18 * f + 3 * k + 2] = b;
    }
  }
  c.needsUpdate = true;
}

function legend_html(mode, ctx) {
  const swatch = (c, label) => `<span class="lg"><span class="sw" style="background:${css(c)}"></span>${esc(label)}</span>`;
  const gradient = (f, lo, hi, title) => {
    const stops = [0, 0.25, 0.5, 0.75, 1].map((t) => css(f(t))).join(',');
    return `<div>${esc(title)}</div><div class="grad" style="background:linear-gradient(90deg,${stops})"></div><div class="gl"><span>${esc(lo)}</span><span>${esc(hi)}</span></div>`;
  };
  let html = '';
  if (mode === 'sj') html = gradient((t) => sj_color(t), '≤0', '1', 'scaled Jacobian per quad');
  else if (mode === 'angle') html = gradient((t) => deviation_color(60 * t), '0°', '≥60°', 'max |corner angle − 90°|');
  else if (mode === 'fallback')
    html = swatch([0.9, 0.15, 0.1], 'fallback') + swatch([1, 0.6, 0.1], 'demoted') + swatch([0.78, 0.8, 0.82], 'first method');
  else if (mode === 'submeshes') html = 'one colour per submesh';
  else if (mode === 'overlay') html = swatch([0.95, 0.55, 0.15], 'input (translucent)') + swatch([0.65, 0.75, 0.9], 'output');
  if (ctx.show_curves) html += gradient(ramp, `κ ${ctx.kappa_lo}`, `κ ${ctx.kappa_hi}`, 'curves by κ (hover for numbers)');
  if (ctx.show_sing)
    html += '<div>singularities by valence</div>' + Object.keys(kValenceColors).map((v) => swatch(kValenceColors[v], v === '7' ? '7+' : v)).join('');
  return html;
}

async function start() {
  const { meta, arrays } = await decode_report(document);
  const report = meta.report;
  const pos = arrays.out_pos, quads = arrays.out_quads, sub = arrays.out_sub, sj = arrays.out_sj, dev = arrays.out_dev;
  const nq = quads.length / 4;
  const curve_off = arrays.curve_off, curve_verts = arrays.curve_verts;
  const n_curves = curve_off.length - 1;
  let n_sub = 0;
  for (let f = 0; f < nq; ++f) n_sub = Math.max(n_sub, sub[f] + 1);
  const counts = {
    submeshes: report && report.submeshes ? report.submeshes.length : n_sub,
    curves: n_curves,
    quads: nq,
    singularities: arrays.sing_ids.length,
  };
  api.counts = counts;

  document.title = meta.title;
  $('title').textContent = meta.title;
  $('panels').innerHTML =
    summary_panel(meta, counts) + timings_panel(meta) + stitching_panel(meta) + histograms_panel(meta) + submesh_panel(meta);

  // ---- scene ----
  const view = $('view');
  const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
  renderer.setSize(view.clientWidth, view.clientHeight);
  renderer.setClearColor(new Color(0xf4f5f7));
  view.appendChild(renderer.domElement);
  const scene = new Scene();
  const camera = new PerspectiveCamera(35, view.clientWidth / view.clientHeight, 1e-3, 1e3);
  scene.add(new HemisphereLight(0xffffff, 0x667080, 1.6));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, 1.4, 2);
  camera.add(sun);
  scene.add(camera);

  const out_geom = quad_geometry(pos, quads);
  out_geom.computeBoundingSphere();
  const out_mesh = new Mesh(
    out_geom,
    new MeshLambertMaterial({ vertexColors: true, side: DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }),
  );
  scene.add(out_mesh);
  const wire = new LineSegments(edge_geometry(pos, quads), new LineBasicMaterial({ color: 0x1d2430, transparent: true, opacity: 0.55 }));
  scene.add(wire);

  let in_mesh = null;
  if (arrays.in_pos) {
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(arrays.in_pos, 3));
    g.setIndex(new BufferAttribute(arrays.in_tris, 1));
    g.computeVertexNormals();
    in_mesh = new Mesh(g, new MeshLambertMaterial({ color: 0xc9ccd2, side: DoubleSide, transparent: false }));
    scene.add(in_mesh);
  }

  // Curves, coloured by kappa; segment -> curve for hovering.
  const curves_info = (report && report.curves) || [];
  const kappas = curves_info.map((c) => c.kappa);
  const kappa_lo = kappas.length ? Math.min(...kappas) : 0, kappa_hi = kappas.length ? Math.max(...kappas) : 1;
  const seg_curve = [], cidx = [];
  for (let c = 0; c < n_curves; ++c)
    for (let k = curve_off[c]; k + 1 < curve_off[c + 1]; ++k) {
      cidx.push(curve_verts[k], curve_verts[k + 1]);
      seg_curve.push(c);
    }
  const cpos = new Float32Array(cidx.length * 3), ccol = new Float32Array(cidx.length * 3);
  for (let i = 0; i < cidx.length; ++i) {
    const c = seg_curve[i >> 1];
    const kappa = curves_info[c] ? curves_info[c].kappa : 0;
    const [r, g, b] = ramp((kappa - kappa_lo) / Math.max(1, kappa_hi - kappa_lo));
    cpos.set(pos.subarray(3 * cidx[i], 3 * cidx[i] + 3), 3 * i);
    ccol.set([r, g, b], 3 * i);
  }
  const cgeom = new BufferGeometry();
  cgeom.setAttribute('position', new BufferAttribute(cpos, 3));
  cgeom.setAttribute('color', new BufferAttribute(ccol, 3));
  const curve_lines = new LineSegments(cgeom, new LineBasicMaterial({ vertexColors: true, depthTest: true }));
  curve_lines.renderOrder = 2;
  scene.add(curve_lines);

  // Singularities as dots by valence.
  const sp = new Float32Array(arrays.sing_ids.length * 3), sc = new Float32Array(arrays.sing_ids.length * 3);
  arrays.sing_ids.forEach((v, i) => {
    sp.set(pos.subarray(3 * v, 3 * v + 3), 3 * i);
    sc.set(valence_color(arrays.sing_val[i]), 3 * i);
  });
  const sgeom = new BufferGeometry();
  sgeom.setAttribute('position', new Float32BufferAttribute(sp, 3));
  sgeom.setAttribute('color', new Float32BufferAttribute(sc, 3));
  const sing = new Points(sgeom, new PointsMaterial({ vertexColors: true, size: 5, sizeAttenuation: false }));
  sing.renderOrder = 3;
  scene.add(sing);

  // Camera framing the output.
  const sphere = out_geom.boundingSphere || new Sphere(new Vector3(), 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(sphere.center);
  const dist = sphere.radius / Math.sin((camera.fov * Math.PI) / 360);
  camera.position.copy(sphere.center).add(new Vector3(0.55, 0.45, 1).normalize().multiplyScalar(dist * 1.05));
  camera.near = dist / 100;
  camera.far = dist * 10;
  camera.updateProjectionMatrix();
  controls.update();

  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => {
    renderer.setSize(view.clientWidth, view.clientHeight);
    camera.aspect = view.clientWidth / view.clientHeight;
    camera.updateProjectionMatrix();
    render();
  });

  // ---- modes ----
  const subs = (report && report.submeshes) || [];
  const plain = [0.65, 0.75, 0.9];
  const colorings = {
    output: () => plain,
    overlay: () => plain,
    wireframe: () => [1, 1, 1],
    submeshes: (f) => submesh_color(sub[f]),
    sj: (f) => sj_color(sj[f]),
    angle: (f) => deviation_color(dev[f]),
    fallback: (f) => {
      const s = subs[sub[f]];
      return s && s.fallback ? [0.9, 0.15, 0.1] : s && s.demoted ? [1, 0.6, 0.1] : [0.78, 0.8, 0.82];
    },
  };
  const ctx = { show_wire: true, show_curves: true, show_sing: false, kappa_lo, kappa_hi };
  const apply = () => {
    const mode = api.mode;
    out_mesh.visible = mode !== 'input';
    wire.visible = (ctx.show_wire && mode !== 'input') || mode === 'wireframe';
    curve_lines.visible = ctx.show_curves && mode !== 'input';
    sing.visible = ctx.show_sing && mode !== 'input';
    if (in_mesh) {
      in_mesh.visible = mode === 'input' || mode === 'overlay';
      const m = in_mesh.material;
      m.transparent = mode === 'overlay';
      m.opacity = mode === 'overlay' ? 0.45 : 1;
      m.depthWrite = mode !== 'overlay';
      m.color.setRGB(...(mode === 'overlay' ? [0.95, 0.55, 0.15] : [0.79, 0.8, 0.82]));
      m.needsUpdate = true;
    }
    $('legend').innerHTML =
      legend_html(mode, ctx) +
      (mode === 'input' && meta.input && meta.input.decimated ? '<div class="note">decimated proxy of the input</div>' : '') +
      (mode === 'input' && !in_mesh ? '<div class="note">no input mesh in this report</div>' : '');
    for (const b of document.querySelectorAll('#modes button')) b.classList.toggle('on', b.dataset.mode === mode);
    render();
  };
  api.setMode = (name) => {
    if (!colorings[name] && name !== 'input') return false;
    if (colorings[name]) set_face_colors(out_geom, nq, colorings[name]);
    api.mode = name;
    apply();
    return true;
  };
  $('modes').innerHTML = kModes.map((m) => `<button data-mode="${m}">${esc(kModeLabels[m])}</button>`).join('');
  $('modes').addEventListener('click', (e) => e.target.dataset.mode && api.setMode(e.target.dataset.mode));
  for (const [id, key] of [['t-wire', 'show_wire'], ['t-curves', 'show_curves'], ['t-sing', 'show_sing']]) {
    $(id).checked = ctx[key];
    $(id).addEventListener('change', (e) => {
      ctx[key] = e.target.checked;
      apply();
    });
  }
  api.toggle = (key, on) => {
    ctx[key] = on;
    apply();
  };

  // ---- picking: hover curves, click faces ----
  const ray = new Raycaster();
  const pointer = new Vector2();
  const tip = $('tip');
  const set_pointer = (e) => {
    const r = renderer.domElement.getBoundingClientRect();
    pointer.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(pointer, camera);
  };
  let hover_pending = null;
  renderer.domElement.addEventListener('pointermove', (e) => {
    if (hover_pending || !curve_lines.visible) return;
    hover_pending = requestAnimationFrame(() => {
      hover_pending = null;
      set_pointer(e);
      ray.params.Line.threshold = sphere.radius * 0.008;
      const hit = ray.intersectObject(curve_lines)[0];
      const c = hit ? seg_curve[Math.floor(hit.index / 2)] : -1;
      const info = curves_info[c];
      if (!hit || !info) {
        tip.style.display = 'none';
        return;
      }
      tip.innerHTML = `curve ${c}: κ = ${info.kappa} (κ₀ ${info.continuous.toFixed(2)})<br>objective ${info.objective.toPrecision(3)} · output edges ${info.output_edges}<br>submeshes ${info.submeshes.join(' | ')}`;
      tip.style.display = 'block';
      tip.style.left = `${e.clientX + 14}px`;
      tip.style.top = `${e.clientY + 10}px`;
    });
  });
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => (down = [e.clientX, e.clientY]));
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4 || !out_mesh.visible) return;
    set_pointer(e);
    const hit = ray.intersectObject(out_mesh)[0];
    api.pick(hit ? Math.floor(hit.faceIndex / 2) : -1);
  });
  api.pick = (f) => {
    const el = $('pick');
    if (f < 0 || f >= nq) {
      el.innerHTML = '<h2>Picked face</h2><p class="note">click a face of the output</p>';
      return null;
    }
    const s = subs[sub[f]];
    const info = {
      face: f, submesh: sub[f], class: s ? s.class : null, template: s ? s.template : null, method: s ? s.method : null,
      fallback: s ? s.fallback : null, scaled_jacobian: sj[f], angle_deviation_deg: dev[f],
    };
    el.innerHTML = `<h2>Picked face ${f}</h2><table class="kv">${[
      ['submesh', info.submesh < 0 ? 'unknown' : info.submesh], ['class', info.class ?? '–'], ['template', info.template ?? '–'],
      ['method', info.method ?? '–'], ['fallback', info.fallback ?? 'no'], ['scaled Jacobian', sj[f].toFixed(3)],
      ['max |angle − 90°|', `${dev[f].toFixed(1)}°`],
    ].map(([k, v]) => `<tr><th>${esc(k)}</th><td>${esc(v)}</td></tr>`).join('')}</table>`;
    return info;
  };
  api.pick(-1);

  // Submesh table: click a row to show that submesh in its colour mode.
  $('panels').addEventListener('click', (e) => {
    const row = e.target.closest('tr[data-sub]');
    if (row) api.setMode(subs[row.dataset.sub] && (subs[row.dataset.sub].fallback || subs[row.dataset.sub].demoted) ? 'fallback' : 'submeshes');
  });

  api.setMode('output');
  await new Promise((r) => requestAnimationFrame(() => r()));
  api.ready = true;
}

start().catch((e) => {
  api.error = String((e && e.stack) || e);
  const t = document.getElementById('title');
  if (t) t.textContent = `dcquad report: ${e}`;
  console.error('dcquad viewer:', e);
});

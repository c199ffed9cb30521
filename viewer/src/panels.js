// The side panels: summary, stage timings, stitching figures, histograms, the submesh table.
import { css, submesh_color, valence_color } from './colors.js';

export function esc(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

function fmt(x, digits = 3) {
  if (x === null || x === undefined) return '–';
  if (typeof x !== 'number') return esc(x);
  if (Number.isInteger(x)) return x.toLocaleString('en-US');
  return Math.abs(x) >= 1000 ? x.toFixed(0) : x.toPrecision(digits);
}

function table(rows) {
  return `<table class="kv">${rows.map(([k, v]) => `<tr><th>${esc(k)}</th><td>${v}</td></tr>`).join('')}</table>`;
}

// An SVG bar chart of `counts` with bin labels (first, middle, last).
export function histogram(title, counts, labels, color_of) {
  const w = 300, h = 90, n = counts.length, max = Math.max(1, ...counts);
  const bw = w / n;
  const bars = counts
    .map((c, i) => {
      const bh = (c / max) * (h - 4);
      const fill = color_of ? css(color_of(i)) : '#4a7fc1';
      return `<rect x="${(i * bw).toFixed(2)}" y="${(h - bh).toFixed(2)}" width="${Math.max(0.5, bw - 0.6).toFixed(2)}" height="${bh.toFixed(2)}" fill="${fill}"><title>${esc(labels[i])}: ${c}</title></rect>`;
    })
    .join('');
  const tick = (i, anchor) =>
    `<text x="${(anchor === 'end' ? w : i * bw).toFixed(1)}" y="${h + 12}" text-anchor="${anchor}">${esc(labels[i].split('–')[0])}</text>`;
  return `<div class="hist"><div class="htitle">${esc(title)}</div><svg viewBox="0 -2 ${w} ${h + 16}" width="100%">${bars}${tick(0, 'start')}${tick(Math.floor(n / 2), 'middle')}${`<text x="${w}" y="${h + 12}" text-anchor="end">${esc(labels[n - 1].split('–').pop())}</text>`}</svg></div>`;
}

export function summary_panel(meta, counts) {
  const r = meta.report || {};
  const q = r.quality || {};
  const rows = [
    ['output', `${fmt(meta.output.vertices)} vertices, ${fmt(counts.quads)} quads`],
    ['submeshes', fmt(counts.submeshes)],
    ['curves', fmt(counts.curves)],
    ['singularities', fmt(counts.singularities)],
  ];
  if (r.input) rows.unshift(['input', `${fmt(r.input.vertices)} vertices, ${fmt(r.input.faces)} faces`]);
  if (q.scaled_jacobian) rows.push(['scaled Jacobian', `min ${fmt(q.scaled_jacobian.min)} · mean ${fmt(q.scaled_jacobian.mean)}`]);
  if (q.angle_rsd !== undefined) rows.push(['angle RSD', fmt(q.angle_rsd)]);
  if (q.hausdorff !== undefined && q.hausdorff !== null) rows.push(['Hausdorff / diag', fmt(q.hausdorff)]);
  let note = '';
  if (meta.input && meta.input.decimated)
    note = `<p class="note">The displayed input is a decimated proxy (${fmt(meta.input.displayed_faces)} of ${fmt(meta.input.faces)} faces); every figure on this page is from the full meshes.</p>`;
  return `<h2>Summary</h2>${table(rows)}${note}`;
}

export function timings_panel(meta) {
  const t = meta.report && meta.report.timings_ms;
  if (!t) return '';
  const stages = ['load', 'segment', 'fields', 'stitch', 'quadrangulate', 'merge', 'smooth', 'quality', 'write'];
  const total = t.total || 1;
  const rows = stages
    .filter((s) => t[s] !== undefined)
    .map((s) => [s, `<span class="bar" style="width:${Math.max(1, (100 * t[s]) / total).toFixed(1)}px"></span> ${fmt(t[s])} ms`]);
  rows.push(['total', `${fmt(t.total)} ms on ${fmt(meta.report.threads)} threads`]);
  return `<h2>Stage timings</h2>${table(rows)}`;
}

export function stitching_panel(meta) {
  const s = meta.report && meta.report.stitching;
  if (!s) return '';
  const curves = meta.report.curves || [];
  const off = curves.filter((c) => c.output_edges !== c.kappa).length;
  return `<h2>Stitching</h2>${table([
    ['solver', esc(s.solver)],
    ['integer variables', fmt(s.n_integer_vars)],
    ['objective', fmt(s.objective)],
    ['solve time', `${fmt(s.solve_ms)} ms`],
    ['demoted', fmt(s.demoted)],
    ['curves with output edges ≠ κ', fmt(off)],
  ])}`;
}

export function histograms_panel(meta) {
  const h = meta.histograms;
  const sj_labels = h.sj.map((_, i) => `${(-1 + (2 * i) / h.sj.length).toFixed(2)}–${(-1 + (2 * (i + 1)) / h.sj.length).toFixed(2)}`);
  const ang_w = 360 / h.corner_angle.length;
  const ang_labels = h.corner_angle.map((_, i) => `${(i * ang_w).toFixed(0)}°–${((i + 1) * ang_w).toFixed(0)}°`);
  const val_labels = h.valence.map((_, i) => (i === h.valence.length - 1 ? `${i}+` : `${i}`));
  return `<h2>Histograms <span class="sub">(full output mesh)</span></h2>
    ${histogram('scaled Jacobian per quad', h.sj, sj_labels)}
    ${histogram('corner angles', h.corner_angle, ang_labels)}
    ${histogram('valence of interior vertices', h.valence, val_labels, (i) => (i === 4 ? [0.55, 0.6, 0.65] : valence_color(i)))}`;
}

export function submesh_panel(meta, limit = 1500) {
  const subs = (meta.report && meta.report.submeshes) || [];
  if (!subs.length) return '';
  const rows = subs.slice(0, limit).map((s) => {
    const flagged = s.fallback || s.demoted;
    return `<tr class="${flagged ? 'flag' : ''}" data-sub="${s.id}" title="${esc(s.fallback || '')}"><td><span class="sw" style="background:${css(submesh_color(s.id))}"></span>${s.id}</td><td>${esc(s.class)}</td><td>${esc(s.template || '–')}</td><td>${esc(s.method)}</td><td>${s.fallback ? 'yes' : s.demoted ? 'demoted' : ''}</td><td>${fmt(s.quads)}</td><td>${fmt(s.ms)}</td></tr>`;
  });
  const more = subs.length > limit ? `<p class="note">${subs.length - limit} more submeshes not listed.</p>` : '';
  return `<h2>Submeshes</h2><div class="scroll"><table class="grid"><thead><tr><th>id</th><th>class</th><th>template</th><th>method</th><th>fallback</th><th>quads</th><th>ms</th></tr></thead><tbody>${rows.join('')}</tbody></table></div>${more}`;
}

// Colour maps: all return [r, g, b] in [0, 1].

export function clamp01(x) {
  return x < 0 ? 0 : x > 1 ? 1 : x;
}

// A compact "turbo"-like ramp: blue -> cyan -> green -> yellow -> red.
export function ramp(t) {
  t = clamp01(t);
  const stops = [
    [0.19, 0.07, 0.23], [0.1, 0.5, 0.95], [0.1, 0.85, 0.6], [0.65, 0.95, 0.2], [0.98, 0.6, 0.1], [0.7, 0.05, 0.02],
  ];
  const x = t * (stops.length - 1), i = Math.min(stops.length - 2, Math.floor(x)), f = x - i;
  const a = stops[i], b = stops[i + 1];
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
}

function hsl(h, s, l) {
  const k = (n) => (n + h * 12) % 12;
  const a = s * Math.min(l, 1 - l);
  const f = (n) => l - a * Math.max(-1, Math.min(k(n) - 3, Math.min(9 - k(n), 1)));
  return [f(0), f(8), f(4)];
}

// Distinct colours for submesh ids (golden-ratio hues, alternating lightness).
export function submesh_color(id) {
  if (id < 0) return [0.6, 0.6, 0.6];
  return hsl((id * 0.618033988749895) % 1, 0.65, id % 2 ? 0.55 : 0.68);
}

// Scaled Jacobian: <= 0 (folded) dark red, then red (0) -> yellow -> green (1).
export function sj_color(sj) {
  if (sj <= 0) return [0.45, 0, 0.05];
  const t = clamp01(sj);
  return t < 0.5 ? [0.9, 0.15 + 1.5 * t, 0.1] : [0.9 - 1.6 * (t - 0.5), 0.9, 0.15 + 0.2 * (t - 0.5)];
}

// Angle deviation from 90 degrees: 0 blue ... >= 60 red.
export function deviation_color(deg) {
  return ramp(deg / 60);
}

export const kValenceColors = {
  2: [0.0, 0.75, 0.85], 3: [0.15, 0.35, 0.95], 5: [0.95, 0.2, 0.15], 6: [0.85, 0.1, 0.75], 7: [0.1, 0.1, 0.1],
};
export function valence_color(v) {
  return kValenceColors[Math.min(7, Math.max(2, v))] || [0.5, 0.5, 0.5];
}

export function css([r, g, b]) {
  return `rgb(${Math.round(r * 255)},${Math.round(g * 255)},${Math.round(b * 255)})`;
}

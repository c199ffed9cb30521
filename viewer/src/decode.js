// Reads the data the C++ writer embeds (client/html_report.cpp): a JSON header in
// <script id="dcquad-meta"> and one zlib-deflated, base64 blob in <script id="dcquad-data">
// holding little-endian typed arrays at 4-byte aligned offsets (meta.sections).

const kTypes = { f32: Float32Array, u32: Uint32Array, i32: Int32Array, u8: Uint8Array };

function base64_bytes(text) {
  const raw = atob(text);
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; ++i) out[i] = raw.charCodeAt(i);
  return out;
}

export async function decode_report(doc) {
  const meta = JSON.parse(doc.getElementById('dcquad-meta').textContent);
  const packed = base64_bytes(doc.getElementById('dcquad-data').textContent.trim());
  const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('deflate'));
  const buffer = await new Response(stream).arrayBuffer();
  if (buffer.byteLength !== meta.blob_bytes)
    throw new Error(`dcquad report: blob is ${buffer.byteLength} bytes, header says ${meta.blob_bytes}`);
  const arrays = {};
  for (const [name, s] of Object.entries(meta.sections)) {
    const T = kTypes[s.type];
    if (!T) throw new Error(`dcquad report: unknown section type ${s.type}`);
    arrays[name] = new T(buffer, s.offset, s.count);
  }
  return { meta, arrays };
}

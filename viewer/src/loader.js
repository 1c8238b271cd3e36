// Reading what the page carries: three.js from its inline text, the header
// (JSON) and each map's cell columns (deflate + base64, filtered per column;
// the C++ side is src/view/PackedColumns.cpp, the layout docs/viewer.md).

let THREE = null;

// three.js is inlined as text; modules are created from blob URLs, and the
// module's import of its core is pointed at the core's blob.
async function loadThree() {
  const text = (id) => {
    const element = document.getElementById(id);
    const source = element.textContent;
    element.textContent = '';  // the page keeps no second copy
    return source;
  };
  const blobUrl = (source) => URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
  const coreUrl = blobUrl(text('cndt-three-core'));
  const moduleSource = text('cndt-three-module').split('"./three.core.min.js"').join(JSON.stringify(coreUrl));
  return import(blobUrl(moduleSource));
}

function readHeader() {
  return JSON.parse(document.getElementById('cndt-view').textContent);
}

function base64Bytes(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
  // atob in slices (a multiple of 4 characters), so no huge binary string is built.
  const padding = text.endsWith('==') ? 2 : text.endsWith('=') ? 1 : 0;
  const out = new Uint8Array((text.length / 4) * 3 - padding);
  const slice = 1 << 22;
  let at = 0;
  for (let i = 0; i < text.length; i += slice) {
    const binary = atob(text.slice(i, i + slice));
    for (let k = 0; k < binary.length; ++k) out[at++] = binary.charCodeAt(k);
  }
  return out;
}

async function inflate(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

const COLUMN_TYPES = { u8: Uint8Array, u16: Uint16Array, i16: Int16Array, u32: Uint32Array, f32: Float32Array };

// Undoes a column's filter: bytes un-shuffled, then 16-bit deltas summed.
function decodeColumn(raw, column) {
  const Type = COLUMN_TYPES[column.type];
  if (!Type) throw new Error(`column ${column.name}: unknown type ${column.type}`);
  const size = Type.BYTES_PER_ELEMENT;
  const n = column.count;
  const bytes = raw.subarray(column.offset, column.offset + n * size);
  if (bytes.length !== n * size) throw new Error(`column ${column.name}: the data ends early`);
  const out = new Type(n);
  const outBytes = new Uint8Array(out.buffer);
  if (column.filter === 'none' || size === 1) {
    outBytes.set(bytes);
  } else {
    for (let b = 0; b < size; ++b) {
      const plane = bytes.subarray(b * n, (b + 1) * n);
      for (let i = 0; i < n; ++i) outBytes[i * size + b] = plane[i];
    }
  }
  if (column.filter === 'delta-shuffle') {
    const c = column.components;
    for (let i = c; i < n; ++i) out[i] = out[i] + out[i - c];  // wraps modulo 2^16 on store
  }
  return out;
}

// The columns of one map, by name; `times` collects the milliseconds of
// each step.
async function decodeMap(map, times) {
  const element = document.getElementById(map.element);
  if (!element) throw new Error(`the page has no data for ${map.name}`);
  let t = performance.now();
  const lap = (step) => {
    const now = performance.now();
    times[step] = (times[step] ?? 0) + now - t;
    t = now;
  };
  const bytes = base64Bytes(element.textContent.trim());
  element.textContent = '';
  lap('base64');
  const raw = await inflate(bytes);
  lap('inflate');
  if (raw.length !== map.bytes)
    throw new Error(`the cell data of ${map.name} has ${raw.length} bytes, the header says ${map.bytes}`);
  const columns = {};
  for (const column of map.columns) columns[column.name] = decodeColumn(raw, column);
  lap('columns');
  return columns;
}

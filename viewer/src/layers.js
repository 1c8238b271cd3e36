// The boxes of one map: its leaves and its coarser levels (the octree's
// inner nodes) as instanced unit cubes, cut into spatial chunks (runs of the
// Morton-ordered cells under one node), each chunk drawing the level whose
// boxes are still a couple of pixels wide at its distance.

const MAX_CHUNKS = 400;
const FAR = 1e30;

const BOX_VERTEX = `
uniform vec3 uClipMin;
uniform vec3 uClipMax;
uniform float uScale;
attribute vec3 aCentre;
attribute float aSize;
attribute vec4 aColour;
varying vec3 vColour;
varying vec3 vLocal;
varying vec3 vNormal;
void main() {
  if (aColour.a < 0.5 || any(lessThan(aCentre, uClipMin)) || any(greaterThan(aCentre, uClipMax))) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: nothing drawn
    return;
  }
  // Lit from above: top faces show the exact colour, sides and bottoms darker.
  float shade = normal.z > 0.5 ? 1.0 : (normal.z < -0.5 ? 0.45 : (abs(normal.x) > 0.5 ? 0.8 : 0.65));
  vColour = aColour.rgb * shade;
  vLocal = position;
  vNormal = normal;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(aCentre + position * (aSize * uScale), 1.0);
}`;

const BOX_FRAGMENT = `
varying vec3 vColour;
varying vec3 vLocal;
varying vec3 vNormal;
void main() {
  // A thin dark outline (about one pixel) on boxes that are large on screen.
  vec3 a = abs(vLocal) * 2.0;
  float e = abs(vNormal.x) > 0.5 ? max(a.y, a.z) : (abs(vNormal.y) > 0.5 ? max(a.x, a.z) : max(a.x, a.y));
  float w = fwidth(e);
  float edge = w < 0.25 ? smoothstep(1.0 - 1.5 * w, 1.0 - 0.5 * w, e) : 0.0;
  gl_FragColor = vec4(vColour * (1.0 - 0.35 * edge), 1.0);
}`;

let boxTemplate = null;

function boxAttributes() {
  if (!boxTemplate) {
    const box = new THREE.BoxGeometry(1, 1, 1);
    boxTemplate = { position: box.getAttribute('position'), normal: box.getAttribute('normal'), index: box.getIndex() };
  }
  return boxTemplate;
}

function makeBoxMaterial(clip, scale) {
  return new THREE.ShaderMaterial({
    vertexShader: BOX_VERTEX,
    fragmentShader: BOX_FRAGMENT,
    uniforms: { uClipMin: { value: clip.min }, uClipMax: { value: clip.max }, uScale: { value: scale } },
  });
}

// One set of boxes: the leaves, one coarser level, or the free leaves.
class Level {
  constructor(depth, keys, boxDepth, attributes, resolution, isLeaves) {
    this.depth = depth;
    this.isLeaves = isLeaves;
    this.count = boxDepth.length;
    this.key = keys;
    this.boxDepth = boxDepth;
    this.attributes = attributes;
    this.centre = new Float32Array(3 * this.count);
    this.size = new Float32Array(this.count);
    this.color = new Uint8Array(4 * this.count);
    for (let i = 0; i < this.count; ++i) {
      const cells = 2 ** (16 - boxDepth[i]);
      this.size[i] = cells * resolution;
      for (let a = 0; a < 3; ++a) this.centre[3 * i + a] = (keys[3 * i + a] - 32768 + 0.5 * cells) * resolution;
    }
    this.meshes = [];  // made lazily per chunk
    this.nodeSize = 2 ** (16 - depth) * resolution;  // edge of the level's boxes (pruned leaves aside)
  }
  boxSize() {
    return this.nodeSize;
  }
}

class Chunk {
  constructor(key) {
    this.key = key;
    this.box = new THREE.Box3();
    this.ranges = [];  // per level of the layer: [start, end)
    this.meshes = [];
    this.shown = -1;   // level drawn, -1 none
  }
}

// Runs of equal chunk key in a Morton-ordered key column.
function chunkRuns(keys, count, shift, visit) {
  let start = 0;
  let current = -1;
  for (let i = 0; i < count; ++i) {
    const k = (keys[3 * i] >> shift) + (keys[3 * i + 1] >> shift) * 65536 + (keys[3 * i + 2] >> shift) * 4294967296;
    if (k !== current) {
      if (i > 0) visit(current, start, i);
      current = k;
      start = i;
    }
  }
  if (count > 0) visit(current, start, count);
}

function countRuns(keys, count, shift) {
  let runs = 0;
  chunkRuns(keys, count, shift, () => ++runs);
  return runs;
}

class MapLayer {
  constructor(info, index, columns, palette) {
    this.info = info;
    this.index = index;
    this.columns = columns;
    this.palette = palette;
    this.resolution = info.resolution;
    this.group = new THREE.Group();
    const c = columns;
    const change = c.change ?? null;
    this.leaves = new Level(16, c.key, c.depth,
      { label: c.label, cluster: c.cluster, logOdds: c.logOdds, membership: c.membership, change }, this.resolution, true);
    this.levels = [this.leaves];
    for (const d of info.lod) {
      const p = `lod${d}.`;
      this.levels.push(new Level(d, c[p + 'key'], c[p + 'depth'],
        { label: c[p + 'label'], cluster: c[p + 'cluster'], logOdds: c[p + 'logOdds'], membership: c[p + 'membership'],
          change: c[p + 'changed'] ?? null, cells: c[p + 'cells'] }, this.resolution, false));
    }
    this.free = c.freeDepth.length
      ? new Level(16, c.freeKey, c.freeDepth, { logOdds: c.freeLogOdds }, this.resolution, true) : null;
    // The means of the points, stored as offsets from the leaf centres.
    c.mean = new Float32Array(3 * this.leaves.count);
    for (let i = 0; i < this.leaves.count; ++i)
      for (let a = 0; a < 3; ++a)
        c.mean[3 * i + a] = this.leaves.centre[3 * i + a] + (c.meanOffset[3 * i + a] / 65534) * this.leaves.size[i];
    // Where each cell's histogram entries start.
    this.histStart = new Uint32Array(this.leaves.count + 1);
    for (let i = 0; i < this.leaves.count; ++i) this.histStart[i + 1] = this.histStart[i] + c.histCount[i];
    this.clusterRgb = c.clusterColor;
    this.box = this.boundsOf(this.leaves);
    this.chunks = [];
    this.freeChunks = [];
  }

  boundsOf(level) {
    const box = new THREE.Box3();
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < level.count; ++i) {
      const h = level.size[i] / 2;
      for (let a = 0; a < 3; ++a) {
        const v = level.centre[3 * i + a];
        if (v - h < lo[a]) lo[a] = v - h;
        if (v + h > hi[a]) hi[a] = v + h;
      }
    }
    if (level.count) box.set(new THREE.Vector3(...lo), new THREE.Vector3(...hi));
    return box;
  }

  // Index of cluster `id` in the cluster table (sorted ids), -1 if none.
  clusterIndex(id) {
    if (id === 0) return -1;
    const ids = this.columns.clusterId;
    let lo = 0, hi = ids.length - 1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (ids[mid] === id) return mid;
      if (ids[mid] < id) lo = mid + 1;
      else hi = mid - 1;
    }
    return -1;
  }

  // Chunks: the nodes of one depth (at most the coarsest level's) that have
  // occupied cells, chosen so that there are at most MAX_CHUNKS.
  buildChunks(material, freeMaterial) {
    this.material = material;
    this.freeMaterial = freeMaterial;
    const coarsest = Math.min(16, ...this.levels.map((l) => l.depth));
    let depth = coarsest;
    while (depth > 0 && countRuns(this.leaves.key, this.leaves.count, 16 - depth) > MAX_CHUNKS) --depth;
    this.chunkDepth = depth;
    const shift = 16 - depth;
    const byKey = new Map();
    chunkRuns(this.leaves.key, this.leaves.count, shift, (key) => {
      const chunk = new Chunk(key);
      byKey.set(key, chunk);
      this.chunks.push(chunk);
    });
    this.levels.forEach((level, li) => {
      chunkRuns(level.key, level.count, shift, (key, start, end) => {
        const chunk = byKey.get(key);
        if (!chunk) throw new Error(`level ${level.depth} has boxes outside the chunks of the leaves`);
        chunk.ranges[li] = [start, end];
        for (let i = start; i < end; ++i) this.expand(chunk.box, level, i);
      });
    });
    if (this.free) {
      chunkRuns(this.free.key, this.free.count, shift, (key, start, end) => {
        const chunk = new Chunk(key);
        chunk.ranges[0] = [start, end];
        for (let i = start; i < end; ++i) this.expand(chunk.box, this.free, i);
        this.freeChunks.push(chunk);
      });
    }
  }

  expand(box, level, i) {
    const h = level.size[i] / 2;
    const x = level.centre[3 * i], y = level.centre[3 * i + 1], z = level.centre[3 * i + 2];
    box.expandByPoint(new THREE.Vector3(x - h, y - h, z - h));
    box.expandByPoint(new THREE.Vector3(x + h, y + h, z + h));
  }

  meshOf(chunk, li, level, material) {
    if (chunk.meshes[li]) return chunk.meshes[li];
    const [s, e] = chunk.ranges[li];
    const template = boxAttributes();
    const g = new THREE.InstancedBufferGeometry();
    g.setIndex(template.index);
    g.setAttribute('position', template.position);
    g.setAttribute('normal', template.normal);
    g.setAttribute('aCentre', new THREE.InstancedBufferAttribute(level.centre.subarray(3 * s, 3 * e), 3));
    g.setAttribute('aSize', new THREE.InstancedBufferAttribute(level.size.subarray(s, e), 1));
    g.setAttribute('aColour', new THREE.InstancedBufferAttribute(level.color.subarray(4 * s, 4 * e), 4, true));
    g.instanceCount = e - s;
    g.boundingBox = chunk.box.clone();
    g.boundingSphere = chunk.box.getBoundingSphere(new THREE.Sphere());
    const mesh = new THREE.Mesh(g, material);
    mesh.matrixAutoUpdate = false;
    mesh.visible = false;
    chunk.meshes[li] = mesh;
    level.meshes.push(mesh);
    this.group.add(mesh);
    return mesh;
  }

  recolor(options) {
    for (const level of this.levels) {
      colorLevel(level, this, this.palette, options);
      for (const mesh of level.meshes) mesh.geometry.getAttribute('aColour').needsUpdate = true;
    }
    if (this.free) colorFree(this.free);
  }

  // Picks per chunk the level to draw; returns what is drawn.
  selectLevels(camera, frustum, viewportHeight, detailPx, showBoxes, showFree) {
    const f = viewportHeight / (2 * Math.tan((camera.fov * Math.PI) / 360));
    const drawn = { boxes: 0, chunks: 0, byDepth: {} };
    for (const chunk of this.chunks) {
      let pick = -1;
      if (showBoxes && frustum.intersectsBox(chunk.box)) {
        const d = Math.max(chunk.box.distanceToPoint(camera.position), 1e-3);
        pick = this.levels.length - 1;
        for (let li = 0; li < this.levels.length; ++li) {
          if (!chunk.ranges[li]) continue;
          if ((this.levels[li].boxSize() * f) / d >= detailPx) {
            pick = li;
            break;
          }
        }
        while (pick > 0 && !chunk.ranges[pick]) --pick;
      }
      if (chunk.shown !== pick) {
        if (chunk.shown >= 0) chunk.meshes[chunk.shown].visible = false;
        if (pick >= 0) this.meshOf(chunk, pick, this.levels[pick], this.material).visible = true;
        chunk.shown = pick;
      }
      if (pick >= 0) {
        const [s, e] = chunk.ranges[pick];
        drawn.boxes += e - s;
        drawn.chunks += 1;
        const depth = this.levels[pick].depth;
        drawn.byDepth[depth] = (drawn.byDepth[depth] ?? 0) + (e - s);
      }
    }
    for (const chunk of this.freeChunks) {
      const show = showFree && frustum.intersectsBox(chunk.box);
      if (show) {
        this.meshOf(chunk, 0, this.free, this.freeMaterial).visible = true;
        drawn.boxes += chunk.ranges[0][1] - chunk.ranges[0][0];
      } else if (chunk.meshes[0]) {
        chunk.meshes[0].visible = false;
      }
    }
    return drawn;
  }

  // The levels a chunk draws now, for picking: [{level, start, end}].
  drawnRanges(includeFree) {
    const out = [];
    for (const chunk of this.chunks)
      if (chunk.shown >= 0) {
        const [s, e] = chunk.ranges[chunk.shown];
        out.push({ chunk, level: this.levels[chunk.shown], start: s, end: e, scale: 1 });
      }
    if (includeFree)
      for (const chunk of this.freeChunks)
        if (chunk.meshes[0]?.visible) out.push({ chunk, level: this.free, start: chunk.ranges[0][0], end: chunk.ranges[0][1], scale: FREE_SCALE });
    return out;
  }
}

const FREE_SCALE = 0.3;

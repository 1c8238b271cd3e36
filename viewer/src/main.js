// The viewer: scene, camera, the state of every control, key bindings, and
// the page's scripting interface (window.cndtViewer, used by the tests).

const VIEWS = [['changes', 'changes'], ['first', 'first map'], ['second', 'second map']];
const DETAIL_STEPS = [0.5, 1, 2, 4, 8, 16];

class Viewer {
  constructor(header, layers, palette) {
    this.header = header;
    this.layers = layers;
    this.palette = palette;
    this.two = layers.length === 2;
    this.coloring = 'label';
    this.diffView = this.two ? 'changes' : 'first';
    this.showBoxes = true;
    this.showGaussians = false;
    this.showFree = false;
    this.hiddenClasses = new Set();
    this.detail = 2;  // index into DETAIL_STEPS: boxes at least this many pixels wide
    this.selection = null;
    this.drawn = { boxes: 0, chunks: 0, byDepth: {} };
    this.frameMs = 0;

    const box = new THREE.Box3();
    for (const l of layers) box.union(l.box);
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
    this.bounds = box;
    this.scene = { box: { min: box.min.toArray(), max: box.max.toArray() } };
    for (const l of layers) l.scene = this.scene;
    this.resolution = layers[0].resolution;

    const canvas = document.getElementById('view');
    this.canvas = canvas;
    // Software WebGL (SwiftShader, llvmpipe) pays for every sample: no
    // multisampling there, and coarser boxes by default.
    this.software = softwareRenderer();
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software });
    if (this.software) this.detail = 3;
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0x15171c, 1);
    this.world = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.1, 1000);
    this.frustum = new THREE.Frustum();

    this.clip = { min: new THREE.Vector3(-FAR, -FAR, -FAR), max: new THREE.Vector3(FAR, FAR, FAR) };
    this.heightClip = { low: box.min.z, high: box.max.z };
    const extent = box.getSize(new THREE.Vector3());
    this.boxClip = { on: false, half: Math.max(2 * this.resolution, Math.min(15, 0.25 * Math.max(extent.x, extent.y))) };
    const material = makeBoxMaterial(this.clip, 1);
    const freeMaterial = makeBoxMaterial(this.clip, FREE_SCALE);
    for (const l of layers) {
      l.buildChunks(material, freeMaterial);
      this.world.add(l.group);
    }
    this.ellipsoids = new Ellipsoids(this.clip);
    this.selectionBox = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)),
      new THREE.LineBasicMaterial({ color: 0xffffff }));
    this.selectionBox.visible = false;
    this.world.add(this.selectionBox);
    this.clipHelper = new THREE.Box3Helper(new THREE.Box3(), 0xffcc33);
    this.clipHelper.visible = false;
    this.world.add(this.clipHelper);

    this.counted = this.countChanges();
    this.orbit = new OrbitCamera(this.camera, canvas, () => this.cameraMoved());
    this.orbit.sceneRadius = box.getSize(new THREE.Vector3()).length() / 2;
    this.orbit.minDistance = this.resolution;
    this.orbit.maxDistance = 20 * this.orbit.sceneRadius + 100;
    buildControls(this);
    this.recolor();
    this.resize();
    window.addEventListener('resize', () => this.resize());
    window.addEventListener('keydown', (e) => handleKey(this, e));
    canvas.addEventListener('click', (e) => this.click(e));
    canvas.addEventListener('dblclick', (e) => this.doubleClick(e));
    this.resetView();
  }

  countChanges() {
    const c = { removed: 0, added: 0, kept: 0 };
    if (!this.two) return c;
    for (const v of this.layers[0].columns.change) v === 1 ? ++c.removed : ++c.kept;
    for (const v of this.layers[1].columns.change) if (v === 2) ++c.added;
    return c;
  }

  counts() {
    return { ...this.counted, drawn: this.drawn.boxes, ellipsoids: this.showGaussians ? this.ellipsoids.count : 0 };
  }

  drawnLayers() {
    if (!this.two || this.diffView === 'changes') return this.layers;
    return [this.layers[this.diffView === 'first' ? 0 : 1]];
  }

  // ---- view -------------------------------------------------------------
  startView() {
    const centre = this.bounds.getCenter(new THREE.Vector3());
    const radius = Math.max(this.bounds.getSize(new THREE.Vector3()).length() / 2, 1);
    const fov = (this.camera.fov * Math.PI) / 180;
    const w = this.canvas.clientWidth || window.innerWidth;
    const aspect = Math.max(((w - 2 * (this.viewShift ?? 0)) / w) * this.camera.aspect, 0.2);
    const fit = Math.min(Math.sin(fov / 2), Math.sin(Math.atan(Math.tan(fov / 2) * aspect)));
    return { target: centre.toArray(), distance: (0.85 * radius) / fit, azimuth: -2.2, elevation: 0.75 };
  }

  resetView() {
    this.orbit.set(this.startView());
  }

  topView() {
    this.orbit.set({ azimuth: -Math.PI / 2, elevation: 1.5607 });
  }

  lookAt(point, distance) {
    this.orbit.set({ target: point, distance: distance ?? this.orbit.distance });
  }

  cameraMoved() {
    if (this.boxClip.on) this.updateClip();
    this.scheduleEllipsoids();
    this.requestRender();
  }

  resize() {
    const w = this.canvas.clientWidth || window.innerWidth, h = this.canvas.clientHeight || window.innerHeight;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / Math.max(h, 1);
    // The centre of the view is the middle of what the panel leaves free.
    const panel = document.getElementById('panel').getBoundingClientRect();
    this.viewShift = w > 2.5 * panel.right ? panel.right / 2 : 0;
    if (this.viewShift) this.camera.setViewOffset(w, h, -this.viewShift, 0, w, h);
    else this.camera.clearViewOffset();
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  // ---- state --------------------------------------------------------------
  setColoring(name) {
    if (!COLORINGS.includes(name)) throw new Error(`unknown colouring ${name}`);
    this.coloring = name;
    this.recolor();
  }

  setDiffView(name) {
    if (!this.two) return;
    if (!VIEWS.some(([v]) => v === name)) throw new Error(`unknown view ${name}`);
    this.diffView = name;
    this.recolor();
  }

  toggleClass(id) {
    if (this.hiddenClasses.has(id)) this.hiddenClasses.delete(id);
    else this.hiddenClasses.add(id);
    this.recolor();
  }

  recolor() {
    const shown = new Set(this.drawnLayers());
    for (const layer of this.layers) {
      layer.group.visible = shown.has(layer);
      const diffRole = this.two && this.diffView === 'changes' ? (layer.index === 0 ? 'removed' : 'added') : null;
      layer.recolor({ coloring: this.coloring, hiddenClasses: this.hiddenClasses, diffRole });
    }
    this.setActiveColoring?.(this.coloring);
    this.setActiveView?.(this.diffView);
    buildLegend(this);
    this.scheduleEllipsoids(true);
    this.requestRender();
  }

  setHeightClip(low, high) {
    // Beyond the map's extent a clip changes nothing: keep it there.
    const lo = this.bounds.min.z - this.resolution, hi = this.bounds.max.z + this.resolution;
    const clamp = (v) => Math.min(Math.max(v, lo), hi);
    this.heightClip.low = clamp(Math.min(low, high));
    this.heightClip.high = clamp(Math.max(low, high));
    this.updateClip();
  }

  setBoxClip(on, half) {
    this.boxClip.on = on;
    if (half !== undefined) this.boxClip.half = Math.max(half, this.resolution / 2);
    this.updateClip();
  }

  updateClip() {
    const { min, max } = this.clip;
    min.set(-FAR, -FAR, this.heightClip.low);
    max.set(FAR, FAR, this.heightClip.high);
    if (this.boxClip.on) {
      const t = this.orbit.target, h = this.boxClip.half;
      min.max(new THREE.Vector3(t.x - h, t.y - h, t.z - h));
      max.min(new THREE.Vector3(t.x + h, t.y + h, t.z + h));
      this.clipHelper.box.set(new THREE.Vector3(t.x - h, t.y - h, t.z - h), new THREE.Vector3(t.x + h, t.y + h, t.z + h));
    }
    this.clipHelper.visible = this.boxClip.on;
    this.syncClipControls?.();
    this.scheduleEllipsoids();
    this.requestRender();
  }

  // The Gaussians take the place of the boxes, which would hide them (the
  // checkbox brings the boxes back).
  setGaussians(on) {
    this.showGaussians = on;
    this.showBoxes = !on;
    document.getElementById('show-gaussians').checked = on;
    document.getElementById('show-boxes').checked = !on;
    this.scheduleEllipsoids(true);
    this.requestRender();
  }

  setFree(on) {
    const available = this.layers.some((l) => l.free);
    document.getElementById('free-note').hidden = !on || available;
    this.showFree = on && available;
    document.getElementById('show-free').checked = on;
    this.requestRender();
  }

  // The Gaussians near the orbit centre, rebuilt when the view settles.
  scheduleEllipsoids(now = false) {
    clearTimeout(this.ellipsoidTimer);
    if (!this.showGaussians) {
      if (this.ellipsoids.mesh) this.ellipsoids.mesh.visible = false;
      return;
    }
    const build = () => {
      const t = this.orbit.target;
      const r = this.boxClip.on ? this.boxClip.half * 1.75 : Math.max(10 * this.resolution, 0.6 * this.orbit.distance);
      const candidates = [];
      for (const layer of this.drawnLayers()) {
        const { flags, mean } = layer.columns;
        const color = layer.leaves.color;
        for (let i = 0; i < layer.leaves.count; ++i) {
          if (!(flags[i] & 2) || color[4 * i + 3] === 0) continue;
          const dx = mean[3 * i] - t.x, dy = mean[3 * i + 1] - t.y, dz = mean[3 * i + 2] - t.z;
          if (dx * dx + dy * dy + dz * dz <= r * r) candidates.push({ layer, index: i });
        }
      }
      this.ellipsoids.build(this.world, candidates, t);
      this.requestRender();
    };
    if (now) build();
    else this.ellipsoidTimer = setTimeout(build, 200);
  }

  // ---- drawing ---------------------------------------------------------------
  requestRender() {
    if (this.renderPending) return;
    this.renderPending = true;
    requestAnimationFrame(() => {
      this.renderPending = false;
      this.renderNow();
    });
  }

  renderNow() {
    const t0 = performance.now();
    this.camera.updateMatrixWorld();
    this.frustum.setFromProjectionMatrix(new THREE.Matrix4().multiplyMatrices(this.camera.projectionMatrix, this.camera.matrixWorldInverse));
    const h = this.renderer.getDrawingBufferSize(new THREE.Vector2()).y;
    const drawn = { boxes: 0, chunks: 0, byDepth: {} };
    for (const layer of this.layers) {
      if (!layer.group.visible) continue;
      const d = layer.selectLevels(this.camera, this.frustum, h, DETAIL_STEPS[this.detail], this.showBoxes, this.showFree);
      drawn.boxes += d.boxes;
      drawn.chunks += d.chunks;
      for (const [depth, n] of Object.entries(d.byDepth)) drawn.byDepth[depth] = (drawn.byDepth[depth] ?? 0) + n;
    }
    if (this.ellipsoids.mesh) this.ellipsoids.mesh.visible = this.showGaussians;
    this.drawn = drawn;
    this.renderer.render(this.world, this.camera);
    this.frameMs = performance.now() - t0;
    this.updateStats();
  }

  updateStats() {
    const levels = Object.entries(this.drawn.byDepth).sort((a, b) => b[0] - a[0])
      .map(([d, n]) => (Number(d) === 16 ? `${fmtInt(n)} cells` : `${fmtInt(n)} at depth ${d}`)).join(', ');
    let text = `drawn: ${levels || 'nothing'}`;
    if (this.showGaussians) text += ` · ${fmtInt(this.ellipsoids.count)} Gaussians${this.ellipsoids.capped ? ' (nearest only)' : ''}`;
    text += ` · detail ${DETAIL_STEPS[this.detail]} px${this.software ? ' (software WebGL)' : ''} · frame ${fmt(this.frameMs, 1)} ms`;
    if (this.timing) text += ` · loaded in ${fmt(this.timing.ready / 1000, 2)} s`;
    text += ` · three.js ${this.header.three}`;
    document.getElementById('stats').textContent = text;
  }

  // ---- input -----------------------------------------------------------------
  rayAt(clientX, clientY) {
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    const caster = new THREE.Raycaster();
    caster.setFromCamera(ndc, this.camera);
    return caster.ray;
  }

  pickAt(clientX, clientY) {
    return pickBox(this.rayAt(clientX, clientY), this.layers, this.clip, this.showFree);
  }

  click(e) {
    if ((this.orbit.lastDragDistance ?? 0) > 4) return;
    this.select(this.pickAt(e.clientX, e.clientY));
  }

  doubleClick(e) {
    const pick = this.pickAt(e.clientX, e.clientY);
    if (pick) this.lookAt(Array.from(pick.level.centre.subarray(3 * pick.index, 3 * pick.index + 3)));
  }

  select(pick) {
    this.selection = pick;
    if (pick) {
      const c = pick.level.centre, i = pick.index;
      this.selectionBox.position.set(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
      this.selectionBox.scale.setScalar(pick.level.size[i] * 1.04);
    }
    this.selectionBox.visible = !!pick;
    showInspector(this, pick);
    this.requestRender();
  }

}

function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /SwiftShader|llvmpipe|softpipe|Software/i.test(String(name));
}

async function main() {
  const status = document.getElementById('status');
  try {
    const times = { start: performance.now() };
    THREE = await loadThree();
    const header = readHeader();
    const palette = new Palette(header);
    times.three = performance.now() - times.start;
    const columns = [];
    for (const map of header.maps) {
      status.textContent = `Decoding ${map.name}…`;
      columns.push(await decodeMap(map, times));
    }
    let t = performance.now();
    times.decode = t - times.start - times.three;
    const layers = header.maps.map((info, i) => new MapLayer(info, i, columns[i], palette));
    times.layers = performance.now() - t;
    t = performance.now();
    const viewer = new Viewer(header, layers, palette);
    times.viewer = performance.now() - t;
    t = performance.now();
    viewer.renderNow();
    times.firstFrame = performance.now() - t;
    times.build = performance.now() - times.start - times.three - times.decode;
    times.ready = performance.now();
    viewer.timing = times;
    viewer.updateStats();
    status.classList.add('done');
    window.cndtViewer = scriptingInterface(viewer);
  } catch (e) {
    console.error(e);
    const webgl = /WebGL|context/i.test(String(e)) ? '\nThis browser could not start WebGL; try another browser or enable hardware acceleration.' : '';
    status.textContent = `This page could not show the map: ${e.message || e}${webgl}`;
    status.classList.add('error');
    window.cndtViewer = { ready: false, error: String(e && e.stack ? e.stack : e) };
  }
}

main();

// The panel's controls and the key bindings: each changes the viewer's state
// through its methods, as the scripting interface does.

function buildControls(viewer) {
  document.getElementById('title').textContent = viewer.header.title;
  document.getElementById('maps').innerHTML = viewer.layers.map((l) =>
    `${l.info.name}: ${l.info.mode}, ${l.info.resolution} m, ${fmtInt(l.info.scans)} scans, ${fmtInt(l.info.occupied)} occupied cells, ${fmtInt(l.info.clusters)} clusters`).join('<br>');
  viewer.setActiveColoring = choiceButtons(document.getElementById('coloring'),
    COLORINGS.map((c, i) => [c, c, String(i + 1)]), (c) => viewer.setColoring(c));
  if (viewer.two) {
    document.getElementById('view-section').hidden = false;
    viewer.setActiveView = choiceButtons(document.getElementById('view-choice'),
      VIEWS.map(([v, text]) => [v, text, 'V']), (v) => viewer.setDiffView(v));
    buildRemovedList(viewer);
  }
  const boxes = document.getElementById('show-boxes');
  boxes.addEventListener('change', () => { viewer.showBoxes = boxes.checked; viewer.requestRender(); });
  document.getElementById('show-gaussians').addEventListener('change', (e) => viewer.setGaussians(e.target.checked));
  document.getElementById('show-free').addEventListener('change', (e) => viewer.setFree(e.target.checked));
  const top = document.getElementById('clip-top'), bottom = document.getElementById('clip-bottom');
  const size = document.getElementById('box-size'), boxClip = document.getElementById('box-clip');
  for (const s of [top, bottom]) {
    s.min = viewer.bounds.min.z;
    s.max = viewer.bounds.max.z;
    s.step = viewer.resolution / 2;
  }
  size.min = viewer.resolution;
  size.max = Math.max(viewer.orbit.sceneRadius, 2 * viewer.resolution);
  size.step = viewer.resolution / 2;
  top.addEventListener('input', () => viewer.setHeightClip(viewer.heightClip.low, Number(top.value)));
  bottom.addEventListener('input', () => viewer.setHeightClip(Number(bottom.value), viewer.heightClip.high));
  size.addEventListener('input', () => viewer.setBoxClip(viewer.boxClip.on, Number(size.value)));
  boxClip.addEventListener('change', () => viewer.setBoxClip(boxClip.checked));
  viewer.syncClipControls = () => {
    top.value = viewer.heightClip.high;
    bottom.value = viewer.heightClip.low;
    size.value = viewer.boxClip.half;
    boxClip.checked = viewer.boxClip.on;
    document.getElementById('clip-top-value').textContent = `${fmt(viewer.heightClip.high, 2)} m`;
    document.getElementById('clip-bottom-value').textContent = `${fmt(viewer.heightClip.low, 2)} m`;
    document.getElementById('box-size-value').textContent = `${fmt(viewer.boxClip.half, 1)} m`;
  };
  viewer.syncClipControls();
  document.getElementById('inspector-close').addEventListener('click', () => viewer.select(null));
}


function handleKey(viewer, e) {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  const step = viewer.resolution;
  const actions = {
    1: () => viewer.setColoring('label'), 2: () => viewer.setColoring('cluster'), 3: () => viewer.setColoring('membership'),
    4: () => viewer.setColoring('occupancy'), 5: () => viewer.setColoring('height'),
    v: () => viewer.two && viewer.setDiffView(VIEWS[(VIEWS.findIndex(([v]) => v === viewer.diffView) + 1) % 3][0]),
    g: () => viewer.setGaussians(!viewer.showGaussians),
    f: () => viewer.setFree(!viewer.showFree),
    b: () => viewer.setBoxClip(!viewer.boxClip.on),
    ',': () => viewer.setBoxClip(viewer.boxClip.on, viewer.boxClip.half / 1.25),
    '.': () => viewer.setBoxClip(viewer.boxClip.on, viewer.boxClip.half * 1.25),
    '[': () => viewer.setHeightClip(viewer.heightClip.low, Math.max(viewer.heightClip.high - step, viewer.heightClip.low)),
    ']': () => viewer.setHeightClip(viewer.heightClip.low, viewer.heightClip.high + step),
    '{': () => viewer.setHeightClip(viewer.heightClip.low - step, viewer.heightClip.high),
    '}': () => viewer.setHeightClip(Math.min(viewer.heightClip.low + step, viewer.heightClip.high), viewer.heightClip.high),
    '-': () => { viewer.detail = Math.min(viewer.detail + 1, DETAIL_STEPS.length - 1); viewer.requestRender(); },
    '=': () => { viewer.detail = Math.max(viewer.detail - 1, 0); viewer.requestRender(); },
    '+': () => { viewer.detail = Math.max(viewer.detail - 1, 0); viewer.requestRender(); },
    r: () => viewer.resetView(), t: () => viewer.topView(),
    h: () => document.getElementById('help').classList.toggle('hidden'),
    '?': () => document.getElementById('help').classList.toggle('hidden'),
    escape: () => viewer.select(null),
    arrowleft: () => viewer.orbit.rotate(0.08, 0), arrowright: () => viewer.orbit.rotate(-0.08, 0),
    arrowup: () => viewer.orbit.rotate(0, 0.06), arrowdown: () => viewer.orbit.rotate(0, -0.06),
    pageup: () => viewer.orbit.zoom(1 / 1.2), pagedown: () => viewer.orbit.zoom(1.2),
  };
  const action = actions[e.key.toLowerCase()] ?? actions[e.key];
  if (!action) return;
  if (e.target instanceof HTMLInputElement && e.key.startsWith('Arrow')) return;  // sliders keep their arrows
  e.preventDefault();
  action();
}


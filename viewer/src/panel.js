// The panels over the canvas: colour and map choices, clips, legend, the
// per-object list of what an update removed, and the inspector that shows a
// clicked cell's payload (everything a ClusteredNdtOcTreeNode stores).

function el(tag, attributes = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

const fmt = (v, digits = 3) => (Number.isFinite(v) ? Number(v).toFixed(digits) : String(v));
const fmtInt = (v) => Number(v).toLocaleString('en-US');
const vec = (values, digits = 3) => `(${Array.from(values, (v) => fmt(v, digits)).join(', ')})`;

function choiceButtons(container, options, onPick) {
  container.replaceChildren();
  const buttons = new Map();
  for (const [value, text, key] of options) {
    const b = el('button', { type: 'button', title: key ? `key ${key}` : '', 'data-value': value, onclick: () => onPick(value) }, text);
    buttons.set(value, b);
    container.append(b);
  }
  return (active) => buttons.forEach((b, v) => b.classList.toggle('active', v === active));
}

// The rows of the inspector for box `index` of `level` in `layer`.
function cellRows(viewer, layer, level, index) {
  const res = layer.resolution;
  const rows = [];
  const row = (field, name, value) => rows.push([field, name, value]);
  const depth = level.boxDepth[index];
  const half = depth < 16 ? 2 ** (15 - depth) : 0;
  const k = level.key.subarray(3 * index, 3 * index + 3);
  const centre = level.centre.subarray(3 * index, 3 * index + 3);
  const logOdds = level.attributes.logOdds[index];
  row('key', 'key', `(${k[0] + half}, ${k[1] + half}, ${k[2] + half}), depth ${depth}`);
  row('centre', 'centre', `${vec(centre)} m, edge ${fmt(level.size[index], 2)} m`);
  row('occupancy', 'occupancy', `${fmt(occupancyOf(logOdds), 4)} (log-odds ${fmt(logOdds, 3)})`);
  if (level === layer.free) return rows;
  const c = layer.columns;
  const labelName = (id) => `${viewer.palette.labelName(id)} (${id})`;
  if (!level.isLeaves) {
    row('inner', 'inner node', `${fmtInt(level.attributes.cells[index])} occupied cells below; zoom in for single cells`);
    row('label', 'majority label', labelName(level.attributes.label[index]));
    const cl = level.attributes.cluster[index];
    row('cluster', 'main cluster', cl ? String(cl) : 'none');
    return rows;
  }
  const flags = c.flags[index];
  row('label', 'label', labelName(c.label[index]) + (c.instance[index] ? `, instance ${c.instance[index]}` : ''));
  const hist = [];
  for (let h = layer.histStart[index]; h < layer.histStart[index + 1]; ++h) {
    const full = c.histLabel[h];
    const cls = full & 0xffff, inst = full >>> 16;
    hist.push(`${viewer.palette.labelName(cls)}${inst ? ' #' + inst : ''}: ${fmt(c.histWeight[h], 1)}`);
  }
  row('histogram', 'label histogram', hist.length ? hist.join('<br>') : 'empty');
  const cluster = c.cluster[index];
  if (cluster) {
    const ci = layer.clusterIndex(cluster);
    const size = ci >= 0 ? c.clusterSize[ci] : 0;
    const clusterLabel = ci >= 0 ? viewer.palette.labelName(c.clusterLabel[ci]) : '?';
    row('cluster', 'cluster', `${cluster}: ${fmtInt(size)} cells, ${clusterLabel}`);
  } else {
    row('cluster', 'cluster', 'none');
  }
  row('membership', 'membership', fmt(c.membership[index], 4));
  row('points', 'points N', fmt(c.points[index], 2));
  if (flags & 1) {
    row('mean', 'mean', `${vec(c.mean.subarray(3 * index, 3 * index + 3))} m`);
    const s = c.covariance.subarray(6 * index, 6 * index + 6);
    const m = [[s[0], s[1], s[2]], [s[1], s[3], s[4]], [s[2], s[4], s[5]]];
    row('covariance', 'covariance (m&sup2;)',
      `<table class="matrix">${m.map((r) => `<tr>${r.map((v) => `<td>${v.toExponential(2)}</td>`).join('')}</tr>`).join('')}</table>`);
    row('gaussian', 'Gaussian', flags & 2 ? 'yes (used by the ray model)' : 'not yet (too few points)');
  } else {
    row('mean', 'mean', 'no payload');
  }
  row('hits', 'hits o', fmt(c.hits[index], 3));
  row('passes', 'passes e', fmt(c.passes[index], 3));
  return rows;
}

function rowsTable(rows, prefix = '') {
  return `<table>${rows.map(([field, name, value]) => `<tr data-field="${prefix}${field}"><th>${name}</th><td>${value}</td></tr>`).join('')}</table>`;
}

function showInspector(viewer, pick) {
  const box = document.getElementById('inspector');
  const body = document.getElementById('inspector-body');
  if (!pick) {
    box.hidden = true;
    return;
  }
  const { layer, level, index } = pick;
  const two = viewer.layers.length === 2;
  let title = level === layer.free ? 'free cell' : level.isLeaves ? 'cell' : `inner node (depth ${level.boxDepth[index]})`;
  let html = '';
  if (two) {
    title += ` of ${layer.info.name}`;
    if (level.isLeaves && level !== layer.free) {
      const change = layer.columns.change[index];
      const state = change === 1 ? 'removed by the update' : change === 2 ? 'added by the update' : 'in both maps';
      html += `<div data-field="change" class="sub">${state}</div>`;
    }
  }
  html = `<h3>${title}</h3>` + html + rowsTable(cellRows(viewer, layer, level, index));
  if (two && level.isLeaves && level !== layer.free) {
    const match = layer.columns.match[index];
    if (match !== 0xffffffff) {
      const other = viewer.layers[1 - layer.index];
      html += `<h3>the same cell in ${other.info.name}</h3>` + rowsTable(cellRows(viewer, other, other.leaves, match), 'other-');
    }
  }
  body.innerHTML = html;
  box.hidden = false;
}

function buildLegend(viewer) {
  const legend = document.getElementById('legend');
  const title = document.getElementById('legend-title');
  legend.replaceChildren();
  const palette = viewer.palette;
  if (viewer.diffView === 'changes') {
    title.textContent = 'Changes';
    const d = viewer.counts();
    const entry = (rgb, text, count, field) =>
      legend.append(el('div', { class: 'entry', 'data-field': field }, el('span', { class: 'swatch', style: `background:${cssRgb(rgb)}` }),
        el('span', {}, text), el('span', { class: 'count' }, fmtInt(count))));
    entry(CHANGE_REMOVED, `removed: only in ${viewer.layers[0].info.name}`, d.removed, 'removed');
    entry(CHANGE_ADDED, `added: only in ${viewer.layers[1].info.name}`, d.added, 'added');
    entry([70, 75, 90], 'kept (dimmed, coloured by ' + viewer.coloring + ')', d.kept, 'kept');
  }
  // In the changes view the kept and added cells drawn are the second map's.
  const counted = viewer.diffView === 'changes' ? [viewer.layers[1]] : viewer.drawnLayers();
  if (viewer.coloring === 'label') {
    if (viewer.diffView !== 'changes') title.textContent = 'Labels (click to hide)';
    const counts = new Map();
    for (const layer of counted) for (const id of layer.columns.label) counts.set(id, (counts.get(id) ?? 0) + 1);
    for (const [id, count] of [...counts].sort((a, b) => b[1] - a[1])) {
      const rgb = palette.labelRgb.subarray(3 * id, 3 * id + 3);
      const e = el('div', { class: 'entry' + (viewer.hiddenClasses.has(id) ? ' off' : ''), 'data-label': id, onclick: () => viewer.toggleClass(id) },
        el('span', { class: 'swatch', style: `background:${cssRgb(rgb)}` }), el('span', {}, palette.labelName(id)),
        el('span', { class: 'count' }, fmtInt(count)));
      legend.append(e);
    }
    return;
  }
  if (viewer.coloring === 'cluster') {
    if (viewer.diffView !== 'changes') title.textContent = 'Clusters';
    const n = counted.reduce((s, l) => s + l.columns.clusterId.length, 0);
    legend.append(el('div', {}, `${fmtInt(n)} clusters, one colour each; cells in no cluster grey`));
    return;
  }
  const ends = {
    membership: ['0', 'membership delta', '1'],
    occupancy: ['0', 'occupancy probability', '1'],
    height: [fmt(viewer.scene.box.min[2], 1) + ' m', 'height', fmt(viewer.scene.box.max[2], 1) + ' m'],
  }[viewer.coloring];
  if (viewer.diffView !== 'changes') title.textContent = ends[1];
  const stops = [0, 0.25, 0.5, 0.75, 1].map((v) => `${palette.rampCss(v)} ${v * 100}%`).join(',');
  legend.append(el('div', { class: 'ramp', style: `background:linear-gradient(to right,${stops})` }));
  legend.append(el('div', { class: 'ramp-ends' }, el('span', {}, ends[0]), el('span', {}, ends[2])));
  if (viewer.coloring === 'membership') legend.append(el('div', { class: 'note' }, 'cells in no cluster grey'));
}

function objectName(viewer, o) {
  const name = viewer.palette.labelName(o.label);
  if (o.kind === 'instance') return `${name} ${o.instance}`;
  if (o.kind === 'cluster') return `${name}, cluster ${o.cluster}`;
  return `other ${name} cells`;
}

function buildRemovedList(viewer) {
  const diff = viewer.header.diff;
  const section = document.getElementById('removed-section');
  if (!diff) return;
  section.hidden = false;
  const counts = viewer.counts();
  document.getElementById('removed-summary').innerHTML =
    `<span data-field="removed-count">${fmtInt(counts.removed)}</span> cells of ${viewer.layers[0].info.name} are not occupied in ` +
    `${viewer.layers[1].info.name}; ${fmtInt(counts.added)} are new there. By object (click to look):`;
  const list = document.getElementById('removed-objects');
  list.replaceChildren();
  for (const o of diff.objects) {
    list.append(el('li', { 'data-kind': o.kind, onclick: () => viewer.lookAt(o.centre, 20) },
      `${objectName(viewer, o)}: ${fmtInt(o.removed)} of ${fmtInt(o.cells)} cells`));
  }
}

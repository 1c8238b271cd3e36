// Colours of the boxes: the export's schemes (SemanticKITTI label colours,
// a colour per cluster, the violet-to-yellow ramp for membership, occupancy
// and height), all taken from the header and the cluster table that the C++
// side wrote, so the page and `cndt export --color` agree.

const COLORINGS = ['label', 'cluster', 'membership', 'occupancy', 'height'];
const CHANGE_REMOVED = [235, 50, 50];
const CHANGE_ADDED = [40, 205, 90];
const FREE_COLOR = [120, 200, 170];

class Palette {
  constructor(header) {
    this.labels = new Map(header.labels.map((l) => [l.id, l]));
    this.labelRgb = new Uint8Array(3 * 65536);  // class id -> rgb; unknown classes: class 0's
    const unlabeled = this.labels.get(0)?.color ?? [0, 0, 0];
    for (let id = 0; id < 65536; ++id) this.labelRgb.set(this.labels.get(id)?.color ?? unlabeled, 3 * id);
    this.ramp = Uint8Array.from(header.ramp);
    this.grey = header.unclusteredColor;
  }
  labelName(id) {
    return this.labels.get(id)?.name ?? `class ${id}`;
  }
  rampAt(value, out, at) {
    const v = value >= 0 ? Math.min(value, 1) : 0;  // NaN -> 0
    const i = 3 * Math.round(v * 255);
    out[at] = this.ramp[i];
    out[at + 1] = this.ramp[i + 1];
    out[at + 2] = this.ramp[i + 2];
  }
  rampCss(value) {
    const c = new Uint8Array(3);
    this.rampAt(value, c, 0);
    return `rgb(${c[0]},${c[1]},${c[2]})`;
  }
}

function occupancyOf(logOdds) {
  return 1 - 1 / (1 + Math.exp(logOdds));
}

// Fills level.color (rgba per box) for `coloring`. `view` says what each
// box is in the current two-map view: 'full' (its own colour), 'removed',
// 'added' (changed cells highlighted, kept ones dimmed or hidden).
function colorLevel(level, layer, palette, options) {
  const { coloring, hiddenClasses, diffRole } = options;
  const n = level.count;
  const out = level.color;
  const { label, cluster, logOdds, membership, change } = level.attributes;
  const zLow = layer.scene.box.min[2];
  const zSpan = Math.max(layer.scene.box.max[2] - zLow, 1e-6);
  const clusterRgb = layer.clusterRgb;
  for (let i = 0; i < n; ++i) {
    const o = 4 * i;
    out[o + 3] = 255;
    if (hiddenClasses.size > 0 && hiddenClasses.has(label[i])) {
      out[o + 3] = 0;
      continue;
    }
    if (diffRole) {
      // Leaves hold a CellChange, coarser boxes how many cells below changed:
      // a box is red when any cell below it was removed (what an update
      // removed must show from afar), green when most of its cells are new.
      const c = change[i];
      const changed = level.isLeaves ? c === (diffRole === 'removed' ? 1 : 2)
        : diffRole === 'removed' ? c > 0 : 2 * c >= level.attributes.cells[i];
      if (changed) {
        out.set(diffRole === 'removed' ? CHANGE_REMOVED : CHANGE_ADDED, o);
        continue;
      }
      if (diffRole === 'removed') {  // kept cells of the first map: drawn from the second
        out[o + 3] = 0;
        continue;
      }
    }
    switch (coloring) {
      case 'label': {
        const l = 3 * label[i];
        out[o] = palette.labelRgb[l];
        out[o + 1] = palette.labelRgb[l + 1];
        out[o + 2] = palette.labelRgb[l + 2];
        break;
      }
      case 'cluster': {
        const k = layer.clusterIndex(cluster[i]);
        if (k < 0) out.set(palette.grey, o);
        else out.set(clusterRgb.subarray(3 * k, 3 * k + 3), o);
        break;
      }
      case 'membership':
        if (cluster[i] === 0) out.set(palette.grey, o);
        else palette.rampAt(membership[i], out, o);
        break;
      case 'occupancy':
        palette.rampAt(occupancyOf(logOdds[i]), out, o);
        break;
      default:  // height
        palette.rampAt((level.centre[3 * i + 2] - zLow) / zSpan, out, o);
    }
    if (diffRole === 'added') {  // kept: dimmed towards the background
      out[o] = 30 + 0.3 * out[o];
      out[o + 1] = 32 + 0.3 * out[o + 1];
      out[o + 2] = 38 + 0.3 * out[o + 2];
    }
  }
}

function colorFree(level) {
  for (let i = 0; i < level.count; ++i) {
    level.color.set(FREE_COLOR, 4 * i);
    level.color[4 * i + 3] = 255;
  }
}

function cssRgb(rgb) {
  return `rgb(${rgb[0]},${rgb[1]},${rgb[2]})`;
}

// Which box is under the cursor: a ray from the camera tested against the
// boxes drawn now (the level each chunk shows, visible and inside the clip),
// chunk boxes first. Exact and independent of the GPU.

function rayBox(ox, oy, oz, ix, iy, iz, cx, cy, cz, h) {
  let t0 = (cx - h - ox) * ix, t1 = (cx + h - ox) * ix;
  let near = Math.min(t0, t1), far = Math.max(t0, t1);
  t0 = (cy - h - oy) * iy; t1 = (cy + h - oy) * iy;
  near = Math.max(near, Math.min(t0, t1)); far = Math.min(far, Math.max(t0, t1));
  t0 = (cz - h - oz) * iz; t1 = (cz + h - oz) * iz;
  near = Math.max(near, Math.min(t0, t1)); far = Math.min(far, Math.max(t0, t1));
  return far >= Math.max(near, 0) ? Math.max(near, 0) : Infinity;
}

function insideClip(centre, i, clip) {
  for (let a = 0; a < 3; ++a) {
    const v = centre[3 * i + a];
    if (v < clip.min.getComponent(a) || v > clip.max.getComponent(a)) return false;
  }
  return true;
}

// layers: the layers drawn now; returns {layer, level, index, t} or null.
function pickBox(ray, layers, clip, includeFree) {
  const o = ray.origin, d = ray.direction;
  const ix = 1 / d.x, iy = 1 / d.y, iz = 1 / d.z;
  let best = null;
  for (const layer of layers) {
    if (!layer.group.visible) continue;
    for (const r of layer.drawnRanges(includeFree)) {
      const hit = new THREE.Vector3();
      if (!ray.intersectBox(r.chunk.box, hit)) continue;
      if (best && hit.distanceTo(o) > best.t) continue;
      const { centre, size, color } = r.level;
      for (let i = r.start; i < r.end; ++i) {
        if (color[4 * i + 3] === 0 || !insideClip(centre, i, clip)) continue;
        const t = rayBox(o.x, o.y, o.z, ix, iy, iz, centre[3 * i], centre[3 * i + 1], centre[3 * i + 2], (size[i] * r.scale) / 2);
        if (t < (best ? best.t : Infinity)) best = { layer, level: r.level, index: i, t };
      }
    }
  }
  return best;
}

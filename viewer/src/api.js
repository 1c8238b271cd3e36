// The page's scripting interface, window.cndtViewer: the browser tests and
// bench/viewer_frames.py drive the viewer through it, and so can anyone from
// the browser's console.

function scriptingInterface(viewer) {
  const v = viewer;
  const deg = Math.PI / 180;
  return {
    ready: true,
    header: v.header,
    counts: () => v.counts(),
    timing: () => v.timing,
    bounds: () => ({ min: v.bounds.min.toArray(), max: v.bounds.max.toArray() }),
    setView: ({ target, distance, azimuth, elevation }) =>
      v.orbit.set({ target, distance, azimuth: azimuth === undefined ? undefined : azimuth * deg, elevation: elevation === undefined ? undefined : elevation * deg }),
    // As a drag by (dx, dy) CSS pixels with the right button.
    pan: (dx, dy) => v.orbit.pan(dx, dy),
    view: () => ({ target: v.orbit.target.toArray(), distance: v.orbit.distance, azimuth: v.orbit.azimuth / deg, elevation: v.orbit.elevation / deg }),
    setColoring: (name) => v.setColoring(name),
    setDiffView: (name) => v.setDiffView(name),
    setHeightClip: (low, high) => v.setHeightClip(low, high),
    setBoxClip: (on, half) => v.setBoxClip(on, half),
    setGaussians: (on) => v.setGaussians(on),
    // Boxes at least `px` pixels wide (0.5, 1, 2, 4, 8, 16); 2 by default, 4 on software WebGL.
    setDetail: (px) => { v.detail = Math.max(0, DETAIL_STEPS.indexOf(px)); v.requestRender(); },
    // CSS pixel of a world point, [x, y].
    project: (p) => {
      const q = new THREE.Vector3(p[0], p[1], p[2]).project(v.camera);
      const r = v.canvas.getBoundingClientRect();
      return [r.left + ((q.x + 1) / 2) * r.width, r.top + ((1 - q.y) / 2) * r.height];
    },
    render: () => { v.renderNow(); return v.drawn; },
    // Renders n frames while turning, each waited for (a pixel read back).
    measureFrames: (n = 60) => {
      const gl = v.renderer.getContext();
      const pixel = new Uint8Array(4);
      const times = [], cpu = [];
      for (let i = 0; i < n; ++i) {
        v.orbit.azimuth += (2 * Math.PI) / n;
        v.orbit.update();
        const t0 = performance.now();
        v.renderNow();  // levels chosen, draw calls issued
        cpu.push(performance.now() - t0);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);  // waits for the frame
        times.push(performance.now() - t0);
      }
      const sorted = (a) => a.slice().sort((x, y) => x - y);
      const t = sorted(times), c = sorted(cpu);
      return { frames: n, median: t[n >> 1], p90: t[Math.floor(n * 0.9)], cpuMedian: c[n >> 1], drawn: v.drawn.boxes,
               chunks: v.drawn.chunks };
    },
  };
}

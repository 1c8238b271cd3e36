// The NDT Gaussians of the cells near the orbit centre as ellipsoids: the
// unit sphere mapped by 2 L, L the Cholesky factor of the cell's covariance
// (L L^T = Sigma), is the 2-sigma surface (x - mu)^T Sigma^-1 (x - mu) = 4.

const MAX_ELLIPSOIDS = 60000;
const SIGMAS = 2;

const ELLIPSOID_VERTEX = `
uniform vec3 uClipMin;
uniform vec3 uClipMax;
attribute vec3 aMean;
attribute vec3 aL0;
attribute vec3 aL1;
attribute vec3 aL2;
attribute vec4 aColour;
varying vec3 vColour;
void main() {
  if (any(lessThan(aMean, uClipMin)) || any(greaterThan(aMean, uClipMax))) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  mat3 L = mat3(aL0, aL1, aL2);
  // Normals of the mapped sphere: inverse transpose of L.
  vec3 n = normalize(transpose(inverse(L)) * normal);
  float light = 0.55 + 0.45 * max(dot(n, normalize(vec3(0.3, 0.2, 1.0))), 0.0);
  vColour = aColour.rgb * light;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(aMean + L * position, 1.0);
}`;

const ELLIPSOID_FRAGMENT = `
varying vec3 vColour;
void main() { gl_FragColor = vec4(vColour, 1.0); }`;

// Lower-triangular L with L L^T = S + eps I (S: xx xy xz yy yz zz); the
// small eps keeps flat Gaussians (planes) drawable.
function cholesky(cov, at, out) {
  const xx = cov[at], xy = cov[at + 1], xz = cov[at + 2], yy = cov[at + 3], yz = cov[at + 4], zz = cov[at + 5];
  const eps = 1e-6 + 1e-4 * (xx + yy + zz);
  const l00 = Math.sqrt(Math.max(xx + eps, 1e-12));
  const l10 = xy / l00, l20 = xz / l00;
  const l11 = Math.sqrt(Math.max(yy + eps - l10 * l10, 1e-12));
  const l21 = (yz - l20 * l10) / l11;
  const l22 = Math.sqrt(Math.max(zz + eps - l20 * l20 - l21 * l21, 1e-12));
  out[0] = l00; out[1] = l10; out[2] = l20;  // column 0
  out[3] = 0; out[4] = l11; out[5] = l21;    // column 1
  out[6] = 0; out[7] = 0; out[8] = l22;      // column 2
  return out;
}

class Ellipsoids {
  constructor(clip) {
    this.material = new THREE.ShaderMaterial({
      vertexShader: ELLIPSOID_VERTEX,
      fragmentShader: ELLIPSOID_FRAGMENT,
      uniforms: { uClipMin: { value: clip.min }, uClipMax: { value: clip.max } },
    });
    this.sphere = new THREE.IcosahedronGeometry(1, 2);
    this.mesh = null;
    this.count = 0;
    this.capped = false;
  }

  // cells: [{layer, index}] candidates (visible, with a Gaussian); keeps the
  // MAX_ELLIPSOIDS nearest to `centre`.
  build(scene, candidates, centre) {
    if (this.mesh) {
      scene.remove(this.mesh);
      this.mesh.geometry.dispose();
      this.mesh = null;
    }
    let cells = candidates;
    this.capped = cells.length > MAX_ELLIPSOIDS;
    if (this.capped) {
      for (const c of cells) {
        const m = c.layer.columns.mean;
        c.d = (m[3 * c.index] - centre.x) ** 2 + (m[3 * c.index + 1] - centre.y) ** 2 + (m[3 * c.index + 2] - centre.z) ** 2;
      }
      cells = cells.sort((a, b) => a.d - b.d).slice(0, MAX_ELLIPSOIDS);
    }
    const n = cells.length;
    this.count = n;
    if (n === 0) return;
    const mean = new Float32Array(3 * n), l0 = new Float32Array(3 * n), l1 = new Float32Array(3 * n), l2 = new Float32Array(3 * n);
    const colour = new Uint8Array(4 * n);
    const L = new Float64Array(9);
    cells.forEach((c, k) => {
      const cols = c.layer.columns;
      mean.set(cols.mean.subarray(3 * c.index, 3 * c.index + 3), 3 * k);
      cholesky(cols.covariance, 6 * c.index, L);
      for (let a = 0; a < 3; ++a) {
        l0[3 * k + a] = SIGMAS * L[a];
        l1[3 * k + a] = SIGMAS * L[3 + a];
        l2[3 * k + a] = SIGMAS * L[6 + a];
      }
      colour.set(c.layer.leaves.color.subarray(4 * c.index, 4 * c.index + 4), 4 * k);
    });
    const g = new THREE.InstancedBufferGeometry();
    g.setIndex(this.sphere.getIndex());
    g.setAttribute('position', this.sphere.getAttribute('position'));
    g.setAttribute('normal', this.sphere.getAttribute('normal'));
    g.setAttribute('aMean', new THREE.InstancedBufferAttribute(mean, 3));
    g.setAttribute('aL0', new THREE.InstancedBufferAttribute(l0, 3));
    g.setAttribute('aL1', new THREE.InstancedBufferAttribute(l1, 3));
    g.setAttribute('aL2', new THREE.InstancedBufferAttribute(l2, 3));
    g.setAttribute('aColour', new THREE.InstancedBufferAttribute(colour, 4, true));
    g.instanceCount = n;
    this.mesh = new THREE.Mesh(g, this.material);
    this.mesh.frustumCulled = false;
    scene.add(this.mesh);
  }
}

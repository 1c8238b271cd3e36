// Orbit, pan and zoom around a target point with z up, as octovis does:
// left drag rotates, right drag (or shift + drag) pans, the wheel zooms.

class OrbitCamera {
  constructor(camera, element, onChange) {
    this.camera = camera;
    this.element = element;
    this.onChange = onChange;
    this.target = new THREE.Vector3();
    this.distance = 10;
    this.azimuth = 0;    // radians, around z from +x
    this.elevation = 0.7;  // radians above the xy plane
    this.minDistance = 0.05;
    this.maxDistance = 1e6;
    this.sceneRadius = 100;  // for the far plane; set from the map
    this.drag = null;
    element.addEventListener('pointerdown', (e) => this.pointerDown(e));
    element.addEventListener('pointermove', (e) => this.pointerMove(e));
    element.addEventListener('pointerup', (e) => this.pointerUp(e));
    element.addEventListener('pointercancel', (e) => this.pointerUp(e));
    element.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    element.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  set({ target, distance, azimuth, elevation }) {
    if (target) this.target.set(target[0], target[1], target[2]);
    if (distance !== undefined) this.distance = Math.min(Math.max(distance, this.minDistance), this.maxDistance);
    if (azimuth !== undefined) this.azimuth = azimuth;
    if (elevation !== undefined) this.elevation = Math.min(Math.max(elevation, -1.5607), 1.5607);
    this.update();
  }

  update() {
    const ce = Math.cos(this.elevation);
    const offset = new THREE.Vector3(ce * Math.cos(this.azimuth), ce * Math.sin(this.azimuth), Math.sin(this.elevation));
    this.camera.position.copy(this.target).addScaledVector(offset, this.distance);
    this.camera.up.set(0, 0, 1);
    this.camera.lookAt(this.target);
    this.camera.near = Math.max(this.distance / 2000, 0.01);
    this.camera.far = this.distance * 4 + this.sceneRadius * 4;
    this.camera.updateProjectionMatrix();
    this.camera.updateMatrixWorld();
    this.onChange();
  }

  rotate(dAzimuth, dElevation) {
    this.set({ azimuth: this.azimuth + dAzimuth, elevation: this.elevation + dElevation });
  }

  zoom(factor) {
    this.set({ distance: this.distance * factor });
  }

  // Moves the target by a drag of (dx, dy) CSS pixels: the point under the
  // cursor at the target's depth follows the cursor.
  pan(dx, dy) {
    const metresPerPixel = (2 * this.distance * Math.tan((this.camera.fov * Math.PI) / 360)) / this.element.clientHeight;
    const right = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 1);
    this.target.addScaledVector(right, -dx * metresPerPixel).addScaledVector(up, dy * metresPerPixel);
    this.update();
  }

  pointerDown(e) {
    this.element.focus();
    const panning = e.button === 2 || e.button === 1 || e.shiftKey || e.ctrlKey;
    this.drag = { x: e.clientX, y: e.clientY, panning, moved: 0, id: e.pointerId };
    this.element.setPointerCapture(e.pointerId);
    this.element.classList.add('dragging');
  }

  pointerMove(e) {
    if (!this.drag || e.pointerId !== this.drag.id) return;
    const dx = e.clientX - this.drag.x, dy = e.clientY - this.drag.y;
    this.drag.x = e.clientX;
    this.drag.y = e.clientY;
    this.drag.moved += Math.abs(dx) + Math.abs(dy);
    if (this.drag.panning) this.pan(dx, dy);
    else this.rotate(-dx * 0.006, dy * 0.006);
  }

  pointerUp(e) {
    if (!this.drag || e.pointerId !== this.drag.id) return;
    this.element.classList.remove('dragging');
    this.lastDragDistance = this.drag.moved;
    this.drag = null;
  }

  wheel(e) {
    e.preventDefault();
    const lines = e.deltaMode === 1 ? 40 : e.deltaMode === 2 ? 800 : 1;
    this.zoom(Math.exp(e.deltaY * lines * 0.0015));
  }
}

// The 3D view: every body of the run drawn with few draw calls. Pieces that share a mesh share an
// InstancedMesh (robots apart from the rest, so that fast play hides them by switching a few
// meshes off); a hidden body's instances are scaled to nothing; only the bodies whose pose or
// visibility changed since the last frame are written again.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { visibleAt } from './tracks.js';

const sky = new THREE.Color(0.78, 0.85, 0.93);
const terrainColour = new THREE.Color(0.37, 0.47, 0.3);
const highlight = new THREE.Color(1.0, 0.78, 0.1);
// Sunlight from the south-south-east, high (as the renderer of `rubicon render` has it).
const toSun = new THREE.Vector3(-0.3, -0.6, 0.75).normalize();
const hidden = new THREE.Matrix4().makeScale(0, 0, 0);

// A small, steady brightness change for each component, so that neighbouring panels of one
// colour read as separate pieces (the page draws no outlines).
function shade(index) {
  const h = Math.imul(index + 1, 2654435761) >>> 0;
  return 0.92 + 0.1 * ((h % 1000) / 1000);
}

function geometryOf(mesh) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions.map((v) => v / 1000), 3));
  g.setAttribute('normal', new THREE.Float32BufferAttribute(mesh.normals.map((v) => v / 1000), 3));
  g.computeBoundingSphere();
  return g;
}

export class SiteScene {
  constructor(host, data) {
    this.data = data;
    this.host = host;
    const query = new URLSearchParams(window.location.search);
    this.renderer = new THREE.WebGLRenderer({ antialias: query.get('antialias') !== '0', powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    host.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = sky;

    const min = new THREE.Vector3(...data.bounds.min), max = new THREE.Vector3(...data.bounds.max);
    this.bounds = new THREE.Box3(min, max);
    const radius = Math.max(this.bounds.getSize(new THREE.Vector3()).length() / 2, 5);
    this.radius = radius;
    this.scene.fog = new THREE.Fog(sky, radius * 12, radius * 60);

    this.camera = new THREE.PerspectiveCamera(45, 1, Math.max(radius / 500, 0.05), radius * 200);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.controls.maxPolarAngle = Math.PI * 0.495;  // not below the ground
    this.resetView();

    this.scene.add(new THREE.HemisphereLight(0xe8f0ff, 0x6b6450, 1.7));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.copy(toSun);
    this.scene.add(sun);

    const terrain = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshLambertMaterial({ color: terrainColour }));
    terrain.scale.set(radius * 400, radius * 400, 1);
    terrain.position.set(this.bounds.getCenter(new THREE.Vector3()).x, this.bounds.getCenter(new THREE.Vector3()).y, -0.03);
    this.scene.add(terrain);

    this.buildBodies();
    this.buildGrid();
    this.dirty = true;
    this.time = NaN;
    this.showRobots = true;
    this.drawCalls = 0;
  }

  buildBodies() {
    const data = this.data;
    const geometries = data.meshes.map(geometryOf);
    const material = new THREE.MeshLambertMaterial({ color: 0xffffff });
    // Instances by mesh, robots apart.
    const groups = new Map();
    const groupOf = (mesh, robot) => {
      const key = `${mesh}/${robot ? 1 : 0}`;
      if (!groups.has(key)) groups.set(key, { mesh, robot, count: 0, slots: [] });
      return groups.get(key);
    };
    for (const [i, body] of data.bodies.entries()) {
      body.slots = [];
      for (const piece of body.pieces) {
        const g = groupOf(piece[0], body.robot);
        const offset = new THREE.Matrix4().compose(
          new THREE.Vector3(piece[1] / 1000, piece[2] / 1000, piece[3] / 1000),
          new THREE.Quaternion(piece[4], piece[5], piece[6], piece[7]).normalize(),
          new THREE.Vector3(1, 1, 1));
        body.slots.push({ group: g, index: g.count++, offset });
      }
      body.index = i;
      body.p = new Float64Array(3);
      body.q = new Float64Array([0, 0, 0, 1]);
      body.e = new Float64Array(3);
      body.drawnVisible = undefined;
      body.drawnSegment = undefined;
    }
    this.groups = [];
    for (const g of groups.values()) {
      g.instanced = new THREE.InstancedMesh(geometries[g.mesh], material, g.count);
      g.instanced.frustumCulled = false;  // the instances move: the mesh's own bounds would be stale
      g.instanced.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      this.scene.add(g.instanced);
      this.groups.push(g);
    }
    const colour = new THREE.Color();
    for (const body of data.bodies) {
      const s = body.kind === 'component' ? shade(body.index) : 1;
      colour.setRGB(body.colour[0] * s, body.colour[1] * s, body.colour[2] * s, THREE.SRGBColorSpace);
      body.baseColour = colour.clone();
      for (const slot of body.slots) {
        slot.group.instanced.setColorAt(slot.index, colour);
        slot.group.instanced.setMatrixAt(slot.index, hidden);
      }
    }
    for (const g of this.groups) if (g.instanced.instanceColor) g.instanced.instanceColor.needsUpdate = true;
  }

  buildGrid() {
    // 5 m squares over the ground (the plan's ground body where it has one).
    let box = this.bounds.clone();
    let top = 0;
    for (const body of this.data.bodies) {
      if (body.componentKind !== 'ground' || !body.pieces.length) continue;
      const mesh = this.data.meshes[body.pieces[0][0]];
      const b = new THREE.Box3().setFromArray(mesh.positions.map((v) => v / 1000));
      const p = body.motion ? [body.motion.p[0], body.motion.p[1], body.motion.p[2]] : [0, 0, 0];
      const o = body.pieces[0];
      b.translate(new THREE.Vector3(p[0] + o[1] / 1000, p[1] + o[2] / 1000, p[2] + o[3] / 1000));
      box = b;
      top = b.max.z;
      break;
    }
    const spacing = 5;
    const size = box.getSize(new THREE.Vector3());
    const half = Math.ceil(Math.max(size.x, size.y, 20) / 2 / spacing) * spacing;
    const centre = box.getCenter(new THREE.Vector3());
    this.grid = new THREE.GridHelper(2 * half, (2 * half) / spacing, 0x4d4c3f, 0x6c6a58);
    this.grid.rotation.x = Math.PI / 2;
    this.grid.position.set(Math.round(centre.x / spacing) * spacing, Math.round(centre.y / spacing) * spacing, top + 0.02);
    this.grid.material.transparent = true;
    this.grid.material.opacity = 0.55;
    this.scene.add(this.grid);
  }

  resetView() {
    const c = this.bounds.getCenter(new THREE.Vector3());
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const distance = (this.radius / Math.sin(fov / 2)) * 1.02;
    const from = new THREE.Vector3(-0.62, -0.72, 0.52).normalize();  // the south-west, above
    this.camera.position.copy(c).addScaledVector(from, distance);
    this.controls.target.copy(c);
    this.controls.update();
    this.dirty = true;
  }

  setGrid(on) { this.grid.visible = on; this.dirty = true; }

  setRobots(on) {
    if (on === this.showRobots) return;
    this.showRobots = on;
    for (const g of this.groups) if (g.robot) g.instanced.visible = on;
    this.dirty = true;
  }

  setHighlight(bodyIndex) {
    if (this.highlighted === bodyIndex) return;
    const paint = (i, colour) => {
      if (i === undefined || i < 0) return;
      for (const slot of this.data.bodies[i].slots) {
        slot.group.instanced.setColorAt(slot.index, colour);
        slot.group.instanced.instanceColor.needsUpdate = true;
      }
    };
    if (this.highlighted !== undefined && this.highlighted >= 0) paint(this.highlighted, this.data.bodies[this.highlighted].baseColour);
    this.highlighted = bodyIndex;
    paint(bodyIndex, highlight);
    this.dirty = true;
  }

  // Puts every body where it is at `time`; writes only what changed.
  update(time) {
    if (time === this.time) return;
    this.time = time;
    const m = new THREE.Matrix4(), piece = new THREE.Matrix4();
    const position = new THREE.Vector3(), rotation = new THREE.Quaternion(), scale = new THREE.Vector3(1, 1, 1);
    const along = new THREE.Vector3(), unitZ = new THREE.Vector3(0, 0, 1);
    for (const body of this.data.bodies) {
      const visible = body.rope && !body.motion ? false : visibleAt(body, time);
      const motion = body.motion;
      const segment = motion ? motion.segment(time) : -1;
      const moving = motion && segment >= 0 && segment < motion.count - 1;
      if (visible === body.drawnVisible && !moving && segment === body.drawnSegment) continue;
      body.drawnVisible = visible;
      body.drawnSegment = moving ? NaN : segment;
      if (motion) motion.sample(time, body);
      if (!visible) {
        for (const slot of body.slots) slot.group.instanced.setMatrixAt(slot.index, hidden);
      } else if (body.rope) {
        position.set(body.p[0], body.p[1], body.p[2]);
        along.set(body.e[0] - body.p[0], body.e[1] - body.p[1], body.e[2] - body.p[2]);
        const length = Math.max(along.length(), 1e-6);
        rotation.setFromUnitVectors(unitZ, along.multiplyScalar(1 / length));
        scale.set(body.ropeRadius, body.ropeRadius, length);
        m.compose(position, rotation, scale);
        for (const slot of body.slots) slot.group.instanced.setMatrixAt(slot.index, m);
        scale.set(1, 1, 1);
      } else {
        position.set(body.p[0], body.p[1], body.p[2]);
        rotation.set(body.q[0], body.q[1], body.q[2], body.q[3]);
        m.compose(position, rotation, scale);
        for (const slot of body.slots) slot.group.instanced.setMatrixAt(slot.index, piece.multiplyMatrices(m, slot.offset));
      }
      for (const slot of body.slots) slot.group.changed = true;
    }
    for (const g of this.groups)
      if (g.changed) {
        g.instanced.instanceMatrix.needsUpdate = true;
        g.changed = false;
      }
    this.dirty = true;
  }

  resize() {
    const w = Math.max(this.host.clientWidth, 1), h = Math.max(this.host.clientHeight, 1);
    this.renderer.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.drawCalls = this.renderer.info.render.calls;
    this.dirty = false;
  }
}

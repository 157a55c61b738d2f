// The 3D view: every body of the run drawn with few draw calls. Pieces that share a mesh share an
// InstancedMesh (robots apart from the rest, so that fast play hides them by switching a few
// meshes off); a hidden body's instances are scaled to nothing; only the bodies whose pose or
// visibility changed since the last frame are written again. Components are coloured by their
// state at the time shown (planned: a ghost where it will stand; in progress: from its delivery
// to its placement; placed: its own colour), and can be filtered out.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CameraPresets } from './camera_presets.js';
import { MeasureMarks } from './measure.js';
import { statusAt, visibleAt } from './tracks.js';

const sky = new THREE.Color(0.78, 0.85, 0.93);
const terrainColour = new THREE.Color(0.37, 0.47, 0.3);
// The state colours (docs/viewer.md, "Colours"); the legend shows the same (main.js).
export const stateColours = {
  selected: '#ffc71a',
  progress: '#f2661a',
  planned: '#7fb2e5',
};
const highlight = new THREE.Color(stateColours.selected);
const inProgress = new THREE.Color(stateColours.progress);
const plannedColour = new THREE.Color(stateColours.planned);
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
    // The fog and the clipping planes follow the camera's distance (fitDepth): fixed ones hid
    // the ground and the grid when zoomed far out (all fog, or past the far plane) or lost the
    // depth precision that keeps the grid above the ground.
    this.scene.fog = new THREE.Fog(sky, radius * 12, radius * 60);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.1, radius * 200);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => { this.fitDepth(); this.dirty = true; });
    this.controls.addEventListener('start', () => { if (this.cameraMode === 'operator') this.cameraMode = 'free'; });
    this.controls.maxPolarAngle = Math.PI * 0.495;  // not below the ground
    this.controls.minDistance = 0.5;
    this.controls.maxDistance = radius * 20;
    this.presets = new CameraPresets(this);
    this.resetView();

    this.scene.add(new THREE.HemisphereLight(0xe8f0ff, 0x6b6450, 1.7));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.copy(toSun);
    this.scene.add(sun);

    // The terrain reaches past the fog's end from the farthest the camera may go.
    const terrain = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshLambertMaterial({ color: terrainColour }));
    terrain.scale.set(radius * 400, radius * 400, 1);
    this.terrain = terrain;
    terrain.position.set(this.bounds.getCenter(new THREE.Vector3()).x, this.bounds.getCenter(new THREE.Vector3()).y, -0.03);
    this.scene.add(terrain);

    this.buildBodies();
    this.findFloors();
    this.buildGrid();
    this.measureMarks = new MeasureMarks(this.scene, radius);
    this.dirty = true;
    this.time = NaN;
    this.showRobots = true;
    this.showPlanned = true;
    this.drawCalls = 0;
    this.raycaster = new THREE.Raycaster();
  }

  // Near and far planes and the fog for the camera's distance to its target: the near plane as
  // far out as the closest thing seen allows (depth precision), the far one past the fog's end.
  fitDepth() {
    const d = this.camera.position.distanceTo(this.controls.target);
    this.camera.near = Math.min(Math.max(d / 200, 0.02), 5);
    this.scene.fog.near = d + this.radius * 8;
    this.scene.fog.far = d + this.radius * 40;
    this.camera.far = this.scene.fog.far * 1.5;
    this.camera.updateProjectionMatrix();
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
    // Ghosts: each placed component drawn faint where it will stand, until it is delivered.
    const ghostGroups = new Map();
    this.placedAt = new Map(data.placements.map((p) => [p.body, p.time]));
    for (const body of data.bodies) {
      body.ghostSlots = [];
      body.placedTime = this.placedAt.get(body.index);
      if (body.kind !== 'component' || body.placedTime === undefined || !body.motion) continue;
      for (const slot of body.slots) {
        const mesh = slot.group.mesh;
        if (!ghostGroups.has(mesh)) ghostGroups.set(mesh, { mesh, robot: false, ghost: true, count: 0, shown: 0, slots: [] });
        const g = ghostGroups.get(mesh);
        body.ghostSlots.push({ group: g, index: g.count++, offset: slot.offset });
      }
    }
    const ghostMaterial = new THREE.MeshLambertMaterial({ color: plannedColour, transparent: true, opacity: 0.28, depthWrite: false });
    this.groups = [];
    this.ghostGroups = [...ghostGroups.values()];
    for (const g of [...groups.values(), ...this.ghostGroups]) {
      g.instanced = new THREE.InstancedMesh(geometries[g.mesh], g.ghost ? ghostMaterial : material, g.count);
      g.instanced.frustumCulled = false;  // the instances move: the mesh's own bounds would be stale
      g.instanced.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      g.bodies = new Int32Array(g.count);
      g.instanced.userData.group = g;
      if (g.ghost) g.instanced.visible = false;  // drawn only while one of its ghosts is shown
      this.scene.add(g.instanced);
      if (!g.ghost) this.groups.push(g);
    }
    for (const body of data.bodies) {
      for (const slot of body.slots) slot.group.bodies[slot.index] = body.index;
      for (const slot of body.ghostSlots) {
        slot.group.bodies[slot.index] = body.index;
        slot.group.instanced.setMatrixAt(slot.index, hidden);
      }
      body.filtered = false;
      body.drawnGhost = undefined;
      body.drawnState = undefined;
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

  // Each component's floor as rubicon found it (data.js, docs/rendering.md "Floors": 0 the ground
  // floor; null, here -1, for what does not stand at the end and for bodies that are not components).
  findFloors() {
    let top = -1;
    for (const b of this.data.bodies) {
      b.floor = b.kind === 'component' && Number.isInteger(b.floor) ? b.floor : -1;
      top = Math.max(top, b.floor);
    }
    this.floors = top + 1;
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
    this.fitDepth();
    this.dirty = true;
  }

  setGrid(on) { this.grid.visible = on; this.dirty = true; }

  setPlanned(on) {
    this.showPlanned = on;
    this.redrawAll();
  }

  // Which components pass the filters (main.js): the others are drawn nowhere, ghosts included.
  setFilter(keep) {
    for (const body of this.data.bodies) body.filtered = body.kind === 'component' && body.componentKind !== 'ground' && !keep(body);
    this.redrawAll();
  }

  // Every body written again (a ghost's state is compared with what the filters say now anyway).
  redrawAll() {
    for (const body of this.data.bodies) body.drawnVisible = undefined;
    const t = this.time;
    this.time = NaN;
    this.update(t);
  }

  setRobots(on) {
    if (on === this.showRobots) return;
    this.showRobots = on;
    for (const g of this.groups) if (g.robot) g.instanced.visible = on;
    this.dirty = true;
  }

  setHighlight(bodyIndex) {
    if (this.highlighted === bodyIndex) return;
    const before = this.highlighted;
    this.highlighted = bodyIndex;
    for (const i of [before, bodyIndex]) if (i !== undefined && i >= 0) this.paint(this.data.bodies[i]);
    this.dirty = true;
  }

  // A colouring mode (main.js: components by their lift's share of the load chart): a Map from
  // body index to a CSS colour that replaces the component's own and its in-progress colour (the
  // selection still shows); null: back to the state colours.
  setColourOverride(colours) {
    this.overrideColours = colours ? new Map([...colours].map(([i, c]) => [i, new THREE.Color(c)])) : null;
    for (const body of this.data.bodies) {
      if (body.kind !== 'component') continue;
      body.drawnState = undefined;
      this.paint(body);
    }
    this.dirty = true;
  }

  // The colour a body's first piece is drawn in now, as #rrggbb.
  drawnColour(body) {
    const slot = body.slots[0];
    if (!slot || !slot.group.instanced.instanceColor) return null;
    const c = new THREE.Color();
    slot.group.instanced.getColorAt(slot.index, c);
    return `#${c.getHexString()}`;
  }

  // A component's colour: selected, in progress, or its own (or the colouring mode's).
  paint(body) {
    const state = body.index === this.highlighted ? 'selected' : body.kind === 'component' ? statusAt(body, this.time) : 'site';
    if (state === body.drawnState) return;
    body.drawnState = state;
    const override = this.overrideColours && this.overrideColours.get(body.index);
    const colour = state === 'selected' ? highlight : override && state !== 'site' ? override : state === 'progress' ? inProgress : body.baseColour;
    for (const slot of body.slots) {
      slot.group.instanced.setColorAt(slot.index, colour);
      slot.group.instanced.instanceColor.needsUpdate = true;
    }
  }

  // The body under a point of the canvas (pixels from its top left), and where the ray met it:
  // {body, point} or null. `what`: 'bodies' (components and robots), or 'surfaces' (the terrain too).
  pick(x, y, what = 'bodies') {
    const w = this.renderer.domElement.clientWidth, h = this.renderer.domElement.clientHeight;
    this.raycaster.setFromCamera(new THREE.Vector2((x / w) * 2 - 1, 1 - (y / h) * 2), this.camera);
    const targets = this.groups.filter((g) => g.instanced.visible).map((g) => g.instanced);
    for (const mesh of targets) mesh.boundingSphere = null;  // the instances moved since
    if (what === 'surfaces') targets.push(this.terrain);
    const hits = this.raycaster.intersectObjects(targets, false);
    for (const hit of hits) {
      if (hit.object === this.terrain) return { body: -1, point: hit.point.toArray() };
      const body = this.data.bodies[hit.object.userData.group.bodies[hit.instanceId]];
      if (body && body.drawnVisible) return { body: body.index, point: hit.point.toArray() };
    }
    return null;
  }

  // Where a point of the site (m) is on the canvas, in pixels from its top left.
  screenPoint(p) {
    const v = new THREE.Vector3(...p).project(this.camera);
    const w = this.renderer.domElement.clientWidth, h = this.renderer.domElement.clientHeight;
    return [((v.x + 1) / 2) * w, ((1 - v.y) / 2) * h];
  }

  setMeasure(points) {
    this.measureMarks.set(points);
    this.dirty = true;
  }

  get cameraMode() { return this.presets.mode; }
  set cameraMode(mode) { this.presets.mode = mode; }

  // A camera preset (camera_presets.js): 'overview', 'operator', 'follow', or 'free'.
  setCameraMode(mode) {
    if (mode === 'overview') this.resetView();
    this.presets.choose(mode);
  }

  aimCamera() {
    if (!this.presets.aim()) return;
    this.controls.update();
    this.fitDepth();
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
      if (body.kind === 'component') this.paint(body);
      if (body.ghostSlots.length) {
        const ghost = this.showPlanned && !body.filtered && time < body.placedTime && !visibleAt(body, time);
        if (ghost !== body.drawnGhost) {
          const before = body.drawnGhost === true;
          body.drawnGhost = ghost;
          // Where it stands at the end: its last key.
          const k = body.motion.count - 1, p = body.motion.p, q = body.motion.q;
          m.compose(position.set(p[3 * k], p[3 * k + 1], p[3 * k + 2]), rotation.set(q[4 * k], q[4 * k + 1], q[4 * k + 2], q[4 * k + 3]), scale);
          for (const slot of body.ghostSlots) {
            slot.group.instanced.setMatrixAt(slot.index, ghost ? piece.multiplyMatrices(m, slot.offset) : hidden);
            slot.group.changed = true;
            if (ghost !== before) slot.group.shown += ghost ? 1 : -1;
          }
        }
      }
      const visible = body.filtered ? false : body.rope && !body.motion ? false : visibleAt(body, time);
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
    for (const g of [...this.groups, ...this.ghostGroups])
      if (g.changed) {
        g.instanced.instanceMatrix.needsUpdate = true;
        g.changed = false;
        if (g.ghost) g.instanced.visible = g.shown > 0;
      }
    this.aimCamera();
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

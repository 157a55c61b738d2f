// The camera presets (docs/viewer.md, "camera"): 'overview' (SiteScene.resetView), 'operator'
// (from the active robot's cab, or its top, looking at its load or hook), 'follow' (the camera
// keeps its offset from the load in progress), 'free' (where the user left it).
import * as THREE from 'three';
import { statusAt } from './tracks.js';

export class CameraPresets {
  constructor(site) {
    this.site = site;  // the SiteScene: its data, camera, controls and time
    this.mode = 'overview';
    this.followed = undefined;
  }

  choose(mode) {
    this.mode = mode;
    this.followed = undefined;
    this.site.aimCamera();
  }

  // The robot whose task runs now (the first), or the first robot, and its load: the component
  // in progress that its task carries, or null.
  activeRobot() {
    const { data, time } = this.site;
    const running = data.tasks.find((t) => t.kind === 'robot' && t.feasible && t.start <= time && time < t.end);
    const robot = running ? running.agent : (data.bodies.find((b) => b.kind === 'robot_part') || {}).owner;
    const load = running && running.body >= 0 && statusAt(data.bodies[running.body], time) === 'progress' ? data.bodies[running.body] : null;
    return { robot, load };
  }

  loadInProgress() {
    const { load } = this.activeRobot();
    if (load) return load;
    return this.site.data.bodies.find((b) => b.kind === 'component' && statusAt(b, this.site.time) === 'progress') || null;
  }

  // Moves the camera for the preset at the site's time; false where it left the camera alone.
  aim() {
    const { camera, controls, data } = this.site;
    const target = controls.target;
    if (this.mode === 'follow') {
      const load = this.loadInProgress();
      if (!load) {
        this.followed = undefined;
        return false;
      }
      const at = new THREE.Vector3(...load.p);
      if (this.followed !== load.index) {  // a new load: look at it from the overview's side
        this.followed = load.index;
        const from = new THREE.Vector3(-0.62, -0.72, 0.52).normalize();
        camera.position.copy(at).addScaledVector(from, Math.max(this.site.radius * 0.6, 8));
      } else {
        camera.position.add(at.clone().sub(target));
      }
      target.copy(at);
      return true;
    }
    if (this.mode === 'operator') {
      const { robot, load } = this.activeRobot();
      const parts = data.bodies.filter((b) => b.owner === robot && b.kind === 'robot_part');
      if (!parts.length) return false;
      // The operator sits in the part named cab, where the robot has one; else near its top.
      const cab = parts.find((b) => b.name.endsWith(' cab'));
      const top = cab || parts.reduce((a, b) => (b.p[2] > a.p[2] ? b : a));
      const rope = data.bodies.find((b) => b.owner === robot && b.kind === 'rope');
      const look = load ? new THREE.Vector3(...load.p) : rope ? new THREE.Vector3(...rope.e) : this.site.bounds.getCenter(new THREE.Vector3());
      camera.position.set(top.p[0], top.p[1], top.p[2] - (cab ? 0 : 1.5));
      if (look.distanceTo(camera.position) < 1) look.z -= 5;
      target.copy(look);
      return true;
    }
    return false;
  }
}

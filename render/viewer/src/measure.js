// The distance measure's marks in the 3D view: a dot at each clicked point and the line between,
// drawn over everything (main.js takes the clicks and shows the distance).
import * as THREE from 'three';

const colour = 0xd0119a;

export class MeasureMarks {
  constructor(scene, radius) {
    const dot = new THREE.SphereGeometry(1, 12, 8);
    const material = new THREE.MeshBasicMaterial({ color: colour, depthTest: false });
    this.size = Math.max(radius / 150, 0.05);
    this.dots = [new THREE.Mesh(dot, material), new THREE.Mesh(dot, material)];
    this.line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
      new THREE.LineBasicMaterial({ color: colour, depthTest: false }));
    for (const o of [...this.dots, this.line]) {
      o.visible = false;
      o.renderOrder = 10;
      scene.add(o);
    }
  }

  // No, one or two points ([x, y, z], m).
  set(points) {
    this.dots.forEach((d, i) => {
      d.visible = i < points.length;
      if (d.visible) {
        d.position.set(...points[i]);
        d.scale.setScalar(this.size);
      }
    });
    this.line.visible = points.length === 2;
    if (points.length === 2) {
      this.line.geometry.setFromPoints(points.map((p) => new THREE.Vector3(...p)));
      this.line.geometry.computeBoundingSphere();
    }
  }
}

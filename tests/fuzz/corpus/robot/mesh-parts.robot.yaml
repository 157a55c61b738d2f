# A seed for robot_fuzzer: mesh parts (meshes/ beside the fuzzed file is tests/data/meshes), a
# cylinder, a load chart and goal formulas.
robot: mesh-arm
kind: test arm
units: {length: m, angle: deg}
time_step: 0.5 s
base:
  parameters:
    phi: {initial: 0, step: 5, min: -180, max: 180}
  transform: rotate_z(phi)
tool:
  parameters:
    r: {initial: 4, step: 0.5, min: 2, max: 10}
    h: {initial: 3, step: 0.25, min: 0.5, max: 8}
  transform: translate(r, 0, h)
rules:
  phi: phi + phi_step
  r: r + r_step
  h: h + h_step
frames:
  arm: base * translate(0, 0, 9)
  top: tool * translate(0, 0, 0.5)
parts:
  mast: {frame: base, cylinder: {radius: 0.4, length: 9}, pose: "translate(0, 0, 4.5)", colour: "#808080", on_ground: true}
  body: {frame: arm, mesh: {file: meshes/l-shape.obj, units: m, up: z}}
  cube: {frame: arm, mesh: {file: meshes/cube-mm.stl, units: mm}, pose: "translate(2, 0, 0)"}
  head: {frame: arm, mesh: {file: meshes/box.gltf}, pose: "translate(-2, 0, 0)"}
  rope: {rope: {from: arm, to: top, radius: 0.03}}
  hook: {frame: tool, box: [0.3, 0.3, 0.5], pose: "translate(0, 0, 0.25)"}
load:
  max: 4 t
  chart:
    - [2 m, 4 t]
    - [10 m, 1.5 t]
goals:
  phi: atan2(target.y, target.x)
  r: sqrt(target.x * target.x + target.y * target.y)
  h: target.z

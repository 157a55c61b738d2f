# One change from good.robot.yaml: a dimension named like one of the tool's parameters.
robot: tower-crane
kind: tower crane
time_step: 0.25 s
dimensions:
  theta: {default: 50 m, min: 20 m, max: 90 m}
tool:
  parameters:
    theta: {initial: 0, step: 1 deg, min: -360, max: 360}
    x:     {initial: 20, step: 0.25, min: 2.5, max: 50}
    z:     {initial: 40, step: 0.25, min: 0, max: 50}
  transform: rotate_z(theta) * translate(x, 0, z)
frames:
  slewing: base * translate(0, 0, 52) * rotate_z(theta)
  trolley: slewing * translate(x, 0, 0)
  rope_top: trolley * translate(0, 0, -0.6)
  hook_top: tool * translate(0, 0, 1.2)
parts:
  foundation: {frame: base, box: [6, 6, 1.5], pose: "translate(0, 0, 0.75)", on_ground: true}
  mast:       {frame: base, box: [2, 2, 50.5], pose: "translate(0, 0, 26.75)"}
  jib:        {frame: slewing, box: [50.5, 1.6, 1.8], pose: "translate(26.75, 0, 0.9)"}
  trolley:    {frame: trolley, box: [1.6, 1.4, 0.6], pose: "translate(0, 0, -0.3)"}
  rope:       {rope: {from: rope_top, to: hook_top, radius: 0.06}}
  hook:       {frame: tool, box: [0.6, 0.4, 1.2], pose: "translate(0, 0, 0.6)"}
load:
  frame: tool
  max: 16 t
  chart:
    - [2.5 m, 16 t]
    - [20 m, 16 t]
    - [50 m, 6.4 t]
goals:
  theta: atan2(target.y, target.x)
  x: sqrt(target.x * target.x + target.y * target.y)
  z: target.z

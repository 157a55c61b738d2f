# rubicon robot file (docs/robot-files.md): a tower crane, the paper's "robot crane".
robot: tower-crane
kind: tower crane
description: >
  A flat-top tower crane of the 16-tonne class: a 50 m jib and 50 m height under the hook
  unless the task plan sets them (its dimensions, below), a trolley that runs out along the jib
  and a hook that hoists. It slews (theta), trolleys (x) and hoists (z) one step at a time; the
  base stands where the task plan places it.
sources:
  - "Load rating: 16 t maximum and about 320 t*m of load moment, the class of crane that
    HowStuffWorks describes as '18 metric tons, 300 tonne-meters' (science.howstuffworks.com/
    transport/engines-equipment/tower-crane2.htm); capacity falls with radius as on published
    charts (for example hoe.ae's guide: '16 t' at minimum radius, a few tonnes at 55 m)."
  - "Speeds: slewing about 0.7 rpm (4 deg/s), trolley travel 60 m/min (1 m/s) and hoisting
    60 m/min (1 m/s) are typical of flat-top cranes of this class; the mast section is 2 m square."
  - "The chart below is a generic curve of that class, not one manufacturer's model: use the
    chart of the crane on your site for real lift planning."
time_step: 0.25 s

# What a task plan may set for each crane it uses (docs/robot-files.md, "Dimensions"): a crane is
# erected to the height its building needs, and its jib is assembled to the length its site
# needs. The mast, the slewing platform, the hook's range and the jib follow from them; the load
# chart below is the 50 m jib's (a shorter jib lifts no more at a given radius).
dimensions:
  height: {default: 50 m, min: 20 m, max: 90 m, description: "the hook's highest point above the base"}
  jib:    {default: 50 m, min: 30 m, max: 50 m, description: "the trolley's farthest radius"}

# The crane's base is fixed (no parameters): the task plan says where it stands.
tool:
  parameters:
    theta: {initial: 0, step: 1 deg, min: -360, max: 360}  # slew about the mast, 4 deg/s
    x:     {initial: 20, step: 0.25, min: 2.5, max: jib}      # trolley radius, 1 m/s
    z:     {initial: height - 10, step: 0.25, min: 0, max: height}  # hook (tool origin) height, 1 m/s
  transform: rotate_z(theta) * translate(x, 0, z)

frames:
  slewing: base * translate(0, 0, height + 2) * rotate_z(theta)  # the slewing platform on top of the mast
  trolley: slewing * translate(x, 0, 0)                  # where the trolley runs under the jib
  rope_top: trolley * translate(0, 0, -0.6)              # the sheaves under the trolley
  hook_top: tool * translate(0, 0, 1.2)                  # the top of the hook block

parts:
  foundation:    {frame: base, box: [6, 6, 1.5], pose: "translate(0, 0, 0.75)", colour: "#8c8c8c", on_ground: true}
  mast:          {frame: base, box: [2, 2, height + 0.5], pose: "translate(0, 0, height / 2 + 1.75)", colour: "#f2c100"}
  slewing_unit:  {frame: slewing, box: [3, 3, 1.5], pose: "translate(0, 0, 0.75)", colour: "#f2c100"}
  cab:           {frame: slewing, box: [2, 1.6, 2.2], pose: "translate(1.6, -2.4, 0.6)", colour: "#e8e8e8"}
  jib:           {frame: slewing, box: [jib + 0.5, 1.6, 1.8], pose: "translate(jib / 2 + 1.75, 0, 0.9)", colour: "#f2c100"}
  counter_jib:   {frame: slewing, box: [15, 1.6, 1.2], pose: "translate(-8.5, 0, 0.6)", colour: "#f2c100"}
  counterweight: {frame: slewing, box: [2.4, 2.4, 3], pose: "translate(-13.5, 0, -1.5)", colour: "#707070"}
  trolley:       {frame: trolley, box: [1.6, 1.4, 0.6], pose: "translate(0, 0, -0.3)", colour: "#d0a000"}
  rope:          {rope: {from: rope_top, to: hook_top, radius: 0.06}, colour: "#303030"}
  hook:          {frame: tool, box: [0.6, 0.4, 1.2], pose: "translate(0, 0, 0.6)", colour: "#c83c1e"}

load:
  frame: tool
  max: 16 t
  chart:  # capacity against trolley radius
    - [2.5 m, 16 t]
    - [20 m, 16 t]
    - [25 m, 12.8 t]
    - [30 m, 10.7 t]
    - [35 m, 9.1 t]
    - [40 m, 8 t]
    - [45 m, 7.1 t]
    - [50 m, 6.4 t]

# Inverse kinematics in closed form (optional; without it rubicon solves numerically): the
# parameters that put the hook at a target, given in the base frame.
goals:
  theta: atan2(target.y, target.x)
  x: sqrt(target.x * target.x + target.y * target.y)
  z: target.z

# rubicon task plan (docs/task-plans.md), written by the demonstration-building generator
# (docs/demo-building.md). Regenerate it rather than edit it.
plan: demo-building-two-cranes
description: >-
  A wall-type precast concrete (WR-PC) apartment block: 5 stories of 8 units, 375 wall panels, 240 floor and roof slabs, 40 balcony slabs and 32 pallets of interior materials, erected by 2 tower cranes, a tow-motor and two crews.
currency: JPY
wait_limit: 10 min
site:
  ground: {size: [135.0000, 85.0000], centre: [10.5000, 5.5000]}
  obstacles:
    foundation: {kind: site, box: [48.0000, 12.3050, 0.2000], pose: "translate(24.0000, 6.1525, 0.1000)", density: 2400 kg/m3}
    truck-1: {kind: site, box: [12.0000, 2.5000, 1.2000], pose: "translate(1.0064, -20.0000, 0.6000)"}
    site-office: {kind: site, box: [6.0000, 3.0000, 3.0000], pose: "translate(23.0064, -16.0000, 1.5000)"}
    truck-2: {kind: site, box: [12.0000, 2.5000, 1.2000], pose: "translate(46.9936, 32.3050, 0.6000)"}
components:
  W-F1-U01-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-176.5083)"
    placement: "translate(1.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-178.4641)"
    placement: "translate(1.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-156.6432)"
    placement: "translate(4.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-169.2549)"
    placement: "translate(4.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-79.4649)"
    placement: "translate(3.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-inner-b:
    kind: wall_panel
    box: [2.8100, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-177.6770)"
    placement: "translate(1.5950, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-141.2469)"
    placement: "translate(7.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-160.5711)"
    placement: "translate(7.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-130.4360)"
    placement: "translate(10.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-152.7209)"
    placement: "translate(10.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-53.2891)"
    placement: "translate(9.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-155.7259)"
    placement: "translate(7.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-122.9243)"
    placement: "translate(13.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-145.8379)"
    placement: "translate(13.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-117.5713)"
    placement: "translate(16.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.9165)"
    placement: "translate(16.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.4544)"
    placement: "translate(15.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.1572)"
    placement: "translate(13.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-113.6269)"
    placement: "translate(19.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-134.8702)"
    placement: "translate(19.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-110.6259)"
    placement: "translate(22.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-111.9979)"
    placement: "translate(22.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-28.1989)"
    placement: "translate(21.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-128.0424)"
    placement: "translate(19.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-108.2779)"
    placement: "translate(25.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-114.7199)"
    placement: "translate(25.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-137.5463)"
    placement: "translate(28.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-118.1490)"
    placement: "translate(28.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.3326)"
    placement: "translate(27.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.7538)"
    placement: "translate(25.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-142.5319)"
    placement: "translate(31.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.5643)"
    placement: "translate(31.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-148.2824)"
    placement: "translate(34.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-128.3794)"
    placement: "translate(34.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-51.4883)"
    placement: "translate(33.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-131.7728)"
    placement: "translate(31.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-154.8437)"
    placement: "translate(37.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-136.1859)"
    placement: "translate(37.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-162.1915)"
    placement: "translate(40.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-146.7250)"
    placement: "translate(40.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-65.5549)"
    placement: "translate(39.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-145.6057)"
    placement: "translate(37.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-170.1948)"
    placement: "translate(43.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-160.5534)"
    placement: "translate(43.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-178.6012)"
    placement: "translate(46.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-177.1441)"
    placement: "translate(46.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-83.5320)"
    placement: "translate(45.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-165.9838)"
    placement: "translate(43.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-95.3026)"
    placement: "translate(0.0900, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.9563)"
    placement: "translate(0.0900, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.1547)"
    placement: "translate(0.0900, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-U02-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-63.1711)"
    placement: "translate(6.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-U02-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-69.3497)"
    placement: "translate(6.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-U02-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-73.2830)"
    placement: "translate(6.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-U03-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-41.9269)"
    placement: "translate(12.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-U03-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-50.3173)"
    placement: "translate(12.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-U03-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-56.5271)"
    placement: "translate(12.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-U04-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-30.1567)"
    placement: "translate(18.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-U04-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.9437)"
    placement: "translate(18.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U03-U04-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-44.3747)"
    placement: "translate(18.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-U05-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-23.2384)"
    placement: "translate(24.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-U05-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-29.9526)"
    placement: "translate(24.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U04-U05-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-26.9258)"
    placement: "translate(24.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-U06-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-47.3246)"
    placement: "translate(30.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-U06-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.5384)"
    placement: "translate(30.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U05-U06-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-34.4976)"
    placement: "translate(30.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-U07-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-59.1859)"
    placement: "translate(36.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-U07-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-53.8619)"
    placement: "translate(36.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U06-U07-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-46.7298)"
    placement: "translate(36.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-U08-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-74.8410)"
    placement: "translate(42.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-U08-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-71.6497)"
    placement: "translate(42.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U07-U08-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-66.8486)"
    placement: "translate(42.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-92.8463)"
    placement: "translate(47.9100, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-93.4832)"
    placement: "translate(47.9100, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U08-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-94.4867)"
    placement: "translate(47.9100, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  S-F1-U01-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9656)"
    placement: "translate(1.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9770)"
    placement: "translate(1.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-169.3729)"
    placement: "translate(3.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-172.8421)"
    placement: "translate(3.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.4002)"
    placement: "translate(5.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-165.8793)"
    placement: "translate(5.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-150.5724)"
    placement: "translate(7.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.3159)"
    placement: "translate(7.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-143.0444)"
    placement: "translate(9.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-153.2731)"
    placement: "translate(9.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-136.7539)"
    placement: "translate(11.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-147.8088)"
    placement: "translate(11.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U03-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.5373)"
    placement: "translate(13.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U03-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-142.9288)"
    placement: "translate(13.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U03-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-127.2085)"
    placement: "translate(15.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U03-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-138.6042)"
    placement: "translate(15.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U03-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-123.5972)"
    placement: "translate(17.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U03-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-134.7867)"
    placement: "translate(17.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U04-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-120.5613)"
    placement: "translate(19.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U04-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.4206)"
    placement: "translate(19.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U04-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-117.9870)"
    placement: "translate(21.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U04-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-128.4497)"
    placement: "translate(21.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U04-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-115.7849)"
    placement: "translate(23.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U04-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-117.3866)"
    placement: "translate(23.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U05-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-113.8850)"
    placement: "translate(25.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U05-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-119.4736)"
    placement: "translate(25.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U05-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.4857)"
    placement: "translate(27.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U05-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-121.8691)"
    placement: "translate(27.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U05-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-134.4963)"
    placement: "translate(29.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U05-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-124.6367)"
    placement: "translate(29.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U06-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-137.8670)"
    placement: "translate(31.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U06-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-127.8538)"
    placement: "translate(31.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U06-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.6386)"
    placement: "translate(33.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U06-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.6135)"
    placement: "translate(33.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U06-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-145.8481)"
    placement: "translate(35.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U06-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-136.0236)"
    placement: "translate(35.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U07-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-150.5227)"
    placement: "translate(37.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U07-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.2010)"
    placement: "translate(37.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U07-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-155.6709)"
    placement: "translate(39.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U07-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-147.2553)"
    placement: "translate(39.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U07-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-161.2730)"
    placement: "translate(41.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U07-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-154.2571)"
    placement: "translate(41.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U08-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-167.2714)"
    placement: "translate(43.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U08-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-162.1884)"
    placement: "translate(43.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U08-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-173.5664)"
    placement: "translate(45.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U08-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-170.8880)"
    placement: "translate(45.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U08-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9793)"
    placement: "translate(47.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U08-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9706)"
    placement: "translate(47.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  B-F1-U01:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-174.1341)"
    placement: "translate(3.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U02:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-157.6115)"
    placement: "translate(9.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U03:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-144.2033)"
    placement: "translate(15.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U04:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-108.9008)"
    placement: "translate(21.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U05:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-113.9959)"
    placement: "translate(27.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U06:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-122.4565)"
    placement: "translate(33.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U07:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-138.0711)"
    placement: "translate(39.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U08:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-167.3740)"
    placement: "translate(45.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  P-F2-U01:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-7.9936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(4.4550, 7.7850, 3.1720) * rotate_z(167.6760)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F2-U02:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-11.4936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(10.4550, 7.7850, 3.1720) * rotate_z(149.0960)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F2-U03:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-14.9936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(16.4550, 7.7850, 3.1720) * rotate_z(135.6170)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F2-U04:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-18.4936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(22.4550, 7.7850, 3.1720) * rotate_z(126.3510)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F2-U05:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-21.9936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(28.4550, 7.7850, 3.1720) * rotate_z(119.9021)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F2-U06:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-25.4936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(34.4550, 7.7850, 3.1720) * rotate_z(115.2635)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F2-U07:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-28.9936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(40.4550, 7.7850, 3.1720) * rotate_z(111.8084)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F2-U08:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-32.4936, -13.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(46.4100, 7.7850, 3.1720) * rotate_z(109.1705)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  W-F2-U01-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-176.5083)"
    placement: "translate(1.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-178.4641)"
    placement: "translate(1.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-156.6432)"
    placement: "translate(4.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-169.2549)"
    placement: "translate(4.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-79.4649)"
    placement: "translate(3.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-inner-b:
    kind: wall_panel
    box: [2.8100, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-177.6770)"
    placement: "translate(1.5950, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-141.2469)"
    placement: "translate(7.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-160.5711)"
    placement: "translate(7.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-130.4360)"
    placement: "translate(10.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-152.7209)"
    placement: "translate(10.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-53.2891)"
    placement: "translate(9.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-155.7259)"
    placement: "translate(7.5500, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-122.9243)"
    placement: "translate(13.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-145.8379)"
    placement: "translate(13.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-117.5713)"
    placement: "translate(16.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.9165)"
    placement: "translate(16.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.4544)"
    placement: "translate(15.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.1572)"
    placement: "translate(13.5500, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-113.6269)"
    placement: "translate(19.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-134.8702)"
    placement: "translate(19.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-110.6259)"
    placement: "translate(22.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-111.9979)"
    placement: "translate(22.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-28.1989)"
    placement: "translate(21.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-128.0424)"
    placement: "translate(19.5500, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-108.2779)"
    placement: "translate(25.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-114.7199)"
    placement: "translate(25.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-137.5463)"
    placement: "translate(28.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-118.1490)"
    placement: "translate(28.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.3326)"
    placement: "translate(27.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.7538)"
    placement: "translate(25.5500, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-142.5319)"
    placement: "translate(31.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.5643)"
    placement: "translate(31.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-148.2824)"
    placement: "translate(34.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-128.3794)"
    placement: "translate(34.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-51.4883)"
    placement: "translate(33.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-131.7728)"
    placement: "translate(31.5500, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-154.8437)"
    placement: "translate(37.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-136.1859)"
    placement: "translate(37.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-162.1915)"
    placement: "translate(40.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-146.7250)"
    placement: "translate(40.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-65.5549)"
    placement: "translate(39.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-145.6057)"
    placement: "translate(37.5500, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-170.1948)"
    placement: "translate(43.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-160.5534)"
    placement: "translate(43.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-178.6012)"
    placement: "translate(46.5000, 0.0900, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-177.1441)"
    placement: "translate(46.5000, 10.4100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-83.5320)"
    placement: "translate(45.0000, 2.7200, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-165.9838)"
    placement: "translate(43.5500, 6.5100, 4.4500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-95.3026)"
    placement: "translate(0.0900, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.9563)"
    placement: "translate(0.0900, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.1547)"
    placement: "translate(0.0900, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-U02-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-63.1711)"
    placement: "translate(6.0000, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-U02-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-69.3497)"
    placement: "translate(6.0000, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U01-U02-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-73.2830)"
    placement: "translate(6.0000, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-U03-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-41.9269)"
    placement: "translate(12.0000, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-U03-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-50.3173)"
    placement: "translate(12.0000, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U02-U03-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-56.5271)"
    placement: "translate(12.0000, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-U04-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-30.1567)"
    placement: "translate(18.0000, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-U04-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.9437)"
    placement: "translate(18.0000, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U03-U04-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-44.3747)"
    placement: "translate(18.0000, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-U05-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-23.2384)"
    placement: "translate(24.0000, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-U05-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-29.9526)"
    placement: "translate(24.0000, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U04-U05-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-26.9258)"
    placement: "translate(24.0000, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-U06-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-47.3246)"
    placement: "translate(30.0000, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-U06-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.5384)"
    placement: "translate(30.0000, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U05-U06-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-34.4976)"
    placement: "translate(30.0000, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-U07-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-59.1859)"
    placement: "translate(36.0000, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-U07-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-53.8619)"
    placement: "translate(36.0000, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U06-U07-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-46.7298)"
    placement: "translate(36.0000, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-U08-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-74.8410)"
    placement: "translate(42.0000, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-U08-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-71.6497)"
    placement: "translate(42.0000, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U07-U08-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-66.8486)"
    placement: "translate(42.0000, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-92.8463)"
    placement: "translate(47.9100, 1.8733, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-93.4832)"
    placement: "translate(47.9100, 5.2500, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F2-U08-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-94.4867)"
    placement: "translate(47.9100, 8.6267, 4.4500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  S-F2-U01-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9656)"
    placement: "translate(1.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U01-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9770)"
    placement: "translate(1.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U01-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-169.3729)"
    placement: "translate(3.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U01-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-172.8421)"
    placement: "translate(3.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U01-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.4002)"
    placement: "translate(5.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U01-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-165.8793)"
    placement: "translate(5.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U02-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-150.5724)"
    placement: "translate(7.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U02-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.3159)"
    placement: "translate(7.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U02-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-143.0444)"
    placement: "translate(9.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U02-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-153.2731)"
    placement: "translate(9.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U02-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-136.7539)"
    placement: "translate(11.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U02-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-147.8088)"
    placement: "translate(11.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U03-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.5373)"
    placement: "translate(13.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U03-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-142.9288)"
    placement: "translate(13.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U03-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-127.2085)"
    placement: "translate(15.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U03-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-138.6042)"
    placement: "translate(15.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U03-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-123.5972)"
    placement: "translate(17.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U03-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-134.7867)"
    placement: "translate(17.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U04-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-120.5613)"
    placement: "translate(19.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U04-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.4206)"
    placement: "translate(19.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U04-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-117.9870)"
    placement: "translate(21.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U04-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-128.4497)"
    placement: "translate(21.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U04-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-115.7849)"
    placement: "translate(23.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U04-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-117.3866)"
    placement: "translate(23.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U05-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-113.8850)"
    placement: "translate(25.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U05-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-119.4736)"
    placement: "translate(25.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U05-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.4857)"
    placement: "translate(27.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U05-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-121.8691)"
    placement: "translate(27.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U05-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-134.4963)"
    placement: "translate(29.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U05-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-124.6367)"
    placement: "translate(29.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U06-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-137.8670)"
    placement: "translate(31.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U06-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-127.8538)"
    placement: "translate(31.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U06-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.6386)"
    placement: "translate(33.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U06-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.6135)"
    placement: "translate(33.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U06-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-145.8481)"
    placement: "translate(35.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U06-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-136.0236)"
    placement: "translate(35.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U07-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-150.5227)"
    placement: "translate(37.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U07-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.2010)"
    placement: "translate(37.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U07-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-155.6709)"
    placement: "translate(39.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U07-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-147.2553)"
    placement: "translate(39.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U07-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-161.2730)"
    placement: "translate(41.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U07-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-154.2571)"
    placement: "translate(41.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U08-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-167.2714)"
    placement: "translate(43.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U08-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-162.1884)"
    placement: "translate(43.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U08-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-173.5664)"
    placement: "translate(45.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U08-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-170.8880)"
    placement: "translate(45.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U08-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9793)"
    placement: "translate(47.0000, 2.6250, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F2-U08-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9706)"
    placement: "translate(47.0000, 7.8750, 5.9000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  B-F2-U01:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-174.1341)"
    placement: "translate(3.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F2-U02:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-157.6115)"
    placement: "translate(9.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F2-U03:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-144.2033)"
    placement: "translate(15.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F2-U04:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-108.9008)"
    placement: "translate(21.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F2-U05:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-113.9959)"
    placement: "translate(27.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F2-U06:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-122.4565)"
    placement: "translate(33.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F2-U07:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-138.0711)"
    placement: "translate(39.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F2-U08:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-167.3740)"
    placement: "translate(45.0000, 11.4050, 5.9250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  P-F3-U01:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-7.9936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(4.4550, 7.7850, 6.0720) * rotate_z(167.6760)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F3-U02:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-11.4936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(10.4550, 7.7850, 6.0720) * rotate_z(149.0960)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F3-U03:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-14.9936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(16.4550, 7.7850, 6.0720) * rotate_z(135.6170)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F3-U04:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-18.4936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(22.4550, 7.7850, 6.0720) * rotate_z(126.3510)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F3-U05:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-21.9936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(28.4550, 7.7850, 6.0720) * rotate_z(119.9021)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F3-U06:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-25.4936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(34.4550, 7.7850, 6.0720) * rotate_z(115.2635)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F3-U07:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-28.9936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(40.4550, 7.7850, 6.0720) * rotate_z(111.8084)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F3-U08:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-32.4936, -16.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(46.4100, 7.7850, 6.0720) * rotate_z(109.1705)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  W-F3-U01-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-176.5083)"
    placement: "translate(1.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-178.4641)"
    placement: "translate(1.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-156.6432)"
    placement: "translate(4.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-169.2549)"
    placement: "translate(4.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-79.4649)"
    placement: "translate(3.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-inner-b:
    kind: wall_panel
    box: [2.8100, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-177.6770)"
    placement: "translate(1.5950, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-141.2469)"
    placement: "translate(7.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-160.5711)"
    placement: "translate(7.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-130.4360)"
    placement: "translate(10.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-152.7209)"
    placement: "translate(10.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-53.2891)"
    placement: "translate(9.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-155.7259)"
    placement: "translate(7.5500, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-122.9243)"
    placement: "translate(13.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-145.8379)"
    placement: "translate(13.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-117.5713)"
    placement: "translate(16.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.9165)"
    placement: "translate(16.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.4544)"
    placement: "translate(15.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.1572)"
    placement: "translate(13.5500, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-113.6269)"
    placement: "translate(19.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-134.8702)"
    placement: "translate(19.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-110.6259)"
    placement: "translate(22.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-111.9979)"
    placement: "translate(22.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-28.1989)"
    placement: "translate(21.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-128.0424)"
    placement: "translate(19.5500, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-108.2779)"
    placement: "translate(25.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-114.7199)"
    placement: "translate(25.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-137.5463)"
    placement: "translate(28.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-118.1490)"
    placement: "translate(28.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.3326)"
    placement: "translate(27.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.7538)"
    placement: "translate(25.5500, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-142.5319)"
    placement: "translate(31.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.5643)"
    placement: "translate(31.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-148.2824)"
    placement: "translate(34.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-128.3794)"
    placement: "translate(34.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-51.4883)"
    placement: "translate(33.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-131.7728)"
    placement: "translate(31.5500, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-154.8437)"
    placement: "translate(37.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-136.1859)"
    placement: "translate(37.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-162.1915)"
    placement: "translate(40.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-146.7250)"
    placement: "translate(40.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-65.5549)"
    placement: "translate(39.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-145.6057)"
    placement: "translate(37.5500, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-170.1948)"
    placement: "translate(43.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-160.5534)"
    placement: "translate(43.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-178.6012)"
    placement: "translate(46.5000, 0.0900, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-177.1441)"
    placement: "translate(46.5000, 10.4100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-83.5320)"
    placement: "translate(45.0000, 2.7200, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-165.9838)"
    placement: "translate(43.5500, 6.5100, 7.3500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-95.3026)"
    placement: "translate(0.0900, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.9563)"
    placement: "translate(0.0900, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.1547)"
    placement: "translate(0.0900, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-U02-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-63.1711)"
    placement: "translate(6.0000, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-U02-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-69.3497)"
    placement: "translate(6.0000, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U01-U02-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-73.2830)"
    placement: "translate(6.0000, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-U03-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-41.9269)"
    placement: "translate(12.0000, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-U03-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-50.3173)"
    placement: "translate(12.0000, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U02-U03-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-56.5271)"
    placement: "translate(12.0000, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-U04-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-30.1567)"
    placement: "translate(18.0000, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-U04-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.9437)"
    placement: "translate(18.0000, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U03-U04-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-44.3747)"
    placement: "translate(18.0000, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-U05-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-23.2384)"
    placement: "translate(24.0000, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-U05-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-29.9526)"
    placement: "translate(24.0000, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U04-U05-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-26.9258)"
    placement: "translate(24.0000, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-U06-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-47.3246)"
    placement: "translate(30.0000, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-U06-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.5384)"
    placement: "translate(30.0000, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U05-U06-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-34.4976)"
    placement: "translate(30.0000, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-U07-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-59.1859)"
    placement: "translate(36.0000, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-U07-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-53.8619)"
    placement: "translate(36.0000, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U06-U07-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-46.7298)"
    placement: "translate(36.0000, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-U08-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-74.8410)"
    placement: "translate(42.0000, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-U08-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-71.6497)"
    placement: "translate(42.0000, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U07-U08-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-66.8486)"
    placement: "translate(42.0000, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-92.8463)"
    placement: "translate(47.9100, 1.8733, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-93.4832)"
    placement: "translate(47.9100, 5.2500, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F3-U08-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-94.4867)"
    placement: "translate(47.9100, 8.6267, 7.3500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  S-F3-U01-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9656)"
    placement: "translate(1.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U01-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9770)"
    placement: "translate(1.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U01-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-169.3729)"
    placement: "translate(3.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U01-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-172.8421)"
    placement: "translate(3.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U01-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.4002)"
    placement: "translate(5.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U01-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-165.8793)"
    placement: "translate(5.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U02-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-150.5724)"
    placement: "translate(7.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U02-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.3159)"
    placement: "translate(7.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U02-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-143.0444)"
    placement: "translate(9.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U02-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-153.2731)"
    placement: "translate(9.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U02-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-136.7539)"
    placement: "translate(11.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U02-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-147.8088)"
    placement: "translate(11.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U03-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.5373)"
    placement: "translate(13.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U03-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-142.9288)"
    placement: "translate(13.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U03-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-127.2085)"
    placement: "translate(15.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U03-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-138.6042)"
    placement: "translate(15.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U03-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-123.5972)"
    placement: "translate(17.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U03-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-134.7867)"
    placement: "translate(17.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U04-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-120.5613)"
    placement: "translate(19.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U04-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.4206)"
    placement: "translate(19.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U04-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-117.9870)"
    placement: "translate(21.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U04-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-128.4497)"
    placement: "translate(21.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U04-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-115.7849)"
    placement: "translate(23.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U04-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-117.3866)"
    placement: "translate(23.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U05-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-113.8850)"
    placement: "translate(25.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U05-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-119.4736)"
    placement: "translate(25.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U05-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.4857)"
    placement: "translate(27.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U05-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-121.8691)"
    placement: "translate(27.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U05-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-134.4963)"
    placement: "translate(29.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U05-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-124.6367)"
    placement: "translate(29.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U06-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-137.8670)"
    placement: "translate(31.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U06-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-127.8538)"
    placement: "translate(31.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U06-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.6386)"
    placement: "translate(33.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U06-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.6135)"
    placement: "translate(33.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U06-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-145.8481)"
    placement: "translate(35.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U06-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-136.0236)"
    placement: "translate(35.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U07-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-150.5227)"
    placement: "translate(37.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U07-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.2010)"
    placement: "translate(37.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U07-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-155.6709)"
    placement: "translate(39.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U07-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-147.2553)"
    placement: "translate(39.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U07-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-161.2730)"
    placement: "translate(41.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U07-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-154.2571)"
    placement: "translate(41.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U08-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-167.2714)"
    placement: "translate(43.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U08-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-162.1884)"
    placement: "translate(43.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U08-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-173.5664)"
    placement: "translate(45.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U08-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-170.8880)"
    placement: "translate(45.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U08-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9793)"
    placement: "translate(47.0000, 2.6250, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F3-U08-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9706)"
    placement: "translate(47.0000, 7.8750, 8.8000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  B-F3-U01:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-174.1341)"
    placement: "translate(3.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F3-U02:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-157.6115)"
    placement: "translate(9.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F3-U03:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-144.2033)"
    placement: "translate(15.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F3-U04:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-108.9008)"
    placement: "translate(21.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F3-U05:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-113.9959)"
    placement: "translate(27.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F3-U06:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-122.4565)"
    placement: "translate(33.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F3-U07:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-138.0711)"
    placement: "translate(39.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F3-U08:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-167.3740)"
    placement: "translate(45.0000, 11.4050, 8.8250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  P-F4-U01:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-7.9936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(4.4550, 7.7850, 8.9720) * rotate_z(167.6760)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F4-U02:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-11.4936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(10.4550, 7.7850, 8.9720) * rotate_z(149.0960)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F4-U03:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-14.9936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(16.4550, 7.7850, 8.9720) * rotate_z(135.6170)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F4-U04:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-18.4936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(22.4550, 7.7850, 8.9720) * rotate_z(126.3510)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F4-U05:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-21.9936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(28.4550, 7.7850, 8.9720) * rotate_z(119.9021)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F4-U06:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-25.4936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(34.4550, 7.7850, 8.9720) * rotate_z(115.2635)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F4-U07:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-28.9936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(40.4550, 7.7850, 8.9720) * rotate_z(111.8084)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F4-U08:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-32.4936, -19.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(46.4100, 7.7850, 8.9720) * rotate_z(109.1705)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  W-F4-U01-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-176.5083)"
    placement: "translate(1.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-178.4641)"
    placement: "translate(1.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-156.6432)"
    placement: "translate(4.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-169.2549)"
    placement: "translate(4.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-79.4649)"
    placement: "translate(3.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-inner-b:
    kind: wall_panel
    box: [2.8100, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-177.6770)"
    placement: "translate(1.5950, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-141.2469)"
    placement: "translate(7.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-160.5711)"
    placement: "translate(7.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-130.4360)"
    placement: "translate(10.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-152.7209)"
    placement: "translate(10.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-53.2891)"
    placement: "translate(9.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-155.7259)"
    placement: "translate(7.5500, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-122.9243)"
    placement: "translate(13.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-145.8379)"
    placement: "translate(13.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-117.5713)"
    placement: "translate(16.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.9165)"
    placement: "translate(16.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.4544)"
    placement: "translate(15.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.1572)"
    placement: "translate(13.5500, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-113.6269)"
    placement: "translate(19.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-134.8702)"
    placement: "translate(19.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-110.6259)"
    placement: "translate(22.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-111.9979)"
    placement: "translate(22.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-28.1989)"
    placement: "translate(21.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-128.0424)"
    placement: "translate(19.5500, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-108.2779)"
    placement: "translate(25.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-114.7199)"
    placement: "translate(25.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-137.5463)"
    placement: "translate(28.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-118.1490)"
    placement: "translate(28.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.3326)"
    placement: "translate(27.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.7538)"
    placement: "translate(25.5500, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-142.5319)"
    placement: "translate(31.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.5643)"
    placement: "translate(31.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-148.2824)"
    placement: "translate(34.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-128.3794)"
    placement: "translate(34.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-51.4883)"
    placement: "translate(33.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-131.7728)"
    placement: "translate(31.5500, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-154.8437)"
    placement: "translate(37.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-136.1859)"
    placement: "translate(37.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-162.1915)"
    placement: "translate(40.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-146.7250)"
    placement: "translate(40.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-65.5549)"
    placement: "translate(39.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-145.6057)"
    placement: "translate(37.5500, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-170.1948)"
    placement: "translate(43.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-160.5534)"
    placement: "translate(43.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-178.6012)"
    placement: "translate(46.5000, 0.0900, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-177.1441)"
    placement: "translate(46.5000, 10.4100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-83.5320)"
    placement: "translate(45.0000, 2.7200, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-165.9838)"
    placement: "translate(43.5500, 6.5100, 10.2500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-95.3026)"
    placement: "translate(0.0900, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.9563)"
    placement: "translate(0.0900, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.1547)"
    placement: "translate(0.0900, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-U02-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-63.1711)"
    placement: "translate(6.0000, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-U02-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-69.3497)"
    placement: "translate(6.0000, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U01-U02-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-73.2830)"
    placement: "translate(6.0000, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-U03-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-41.9269)"
    placement: "translate(12.0000, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-U03-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-50.3173)"
    placement: "translate(12.0000, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U02-U03-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-56.5271)"
    placement: "translate(12.0000, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-U04-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-30.1567)"
    placement: "translate(18.0000, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-U04-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.9437)"
    placement: "translate(18.0000, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U03-U04-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-44.3747)"
    placement: "translate(18.0000, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-U05-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-23.2384)"
    placement: "translate(24.0000, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-U05-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-29.9526)"
    placement: "translate(24.0000, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U04-U05-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-26.9258)"
    placement: "translate(24.0000, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-U06-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-47.3246)"
    placement: "translate(30.0000, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-U06-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.5384)"
    placement: "translate(30.0000, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U05-U06-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-34.4976)"
    placement: "translate(30.0000, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-U07-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-59.1859)"
    placement: "translate(36.0000, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-U07-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-53.8619)"
    placement: "translate(36.0000, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U06-U07-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-46.7298)"
    placement: "translate(36.0000, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-U08-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-74.8410)"
    placement: "translate(42.0000, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-U08-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-71.6497)"
    placement: "translate(42.0000, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U07-U08-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-66.8486)"
    placement: "translate(42.0000, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-92.8463)"
    placement: "translate(47.9100, 1.8733, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-93.4832)"
    placement: "translate(47.9100, 5.2500, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F4-U08-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-94.4867)"
    placement: "translate(47.9100, 8.6267, 10.2500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  S-F4-U01-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9656)"
    placement: "translate(1.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U01-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9770)"
    placement: "translate(1.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U01-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-169.3729)"
    placement: "translate(3.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U01-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-172.8421)"
    placement: "translate(3.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U01-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.4002)"
    placement: "translate(5.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U01-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-165.8793)"
    placement: "translate(5.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U02-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-150.5724)"
    placement: "translate(7.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U02-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.3159)"
    placement: "translate(7.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U02-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-143.0444)"
    placement: "translate(9.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U02-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-153.2731)"
    placement: "translate(9.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U02-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-136.7539)"
    placement: "translate(11.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U02-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-147.8088)"
    placement: "translate(11.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U03-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.5373)"
    placement: "translate(13.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U03-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-142.9288)"
    placement: "translate(13.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U03-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-127.2085)"
    placement: "translate(15.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U03-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-138.6042)"
    placement: "translate(15.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U03-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-123.5972)"
    placement: "translate(17.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U03-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-134.7867)"
    placement: "translate(17.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U04-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-120.5613)"
    placement: "translate(19.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U04-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.4206)"
    placement: "translate(19.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U04-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-117.9870)"
    placement: "translate(21.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U04-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-128.4497)"
    placement: "translate(21.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U04-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-115.7849)"
    placement: "translate(23.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U04-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-117.3866)"
    placement: "translate(23.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U05-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-113.8850)"
    placement: "translate(25.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U05-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-119.4736)"
    placement: "translate(25.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U05-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.4857)"
    placement: "translate(27.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U05-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-121.8691)"
    placement: "translate(27.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U05-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-134.4963)"
    placement: "translate(29.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U05-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-124.6367)"
    placement: "translate(29.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U06-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-137.8670)"
    placement: "translate(31.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U06-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-127.8538)"
    placement: "translate(31.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U06-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.6386)"
    placement: "translate(33.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U06-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.6135)"
    placement: "translate(33.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U06-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-145.8481)"
    placement: "translate(35.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U06-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-136.0236)"
    placement: "translate(35.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U07-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-150.5227)"
    placement: "translate(37.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U07-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.2010)"
    placement: "translate(37.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U07-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-155.6709)"
    placement: "translate(39.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U07-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-147.2553)"
    placement: "translate(39.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U07-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-161.2730)"
    placement: "translate(41.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U07-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-154.2571)"
    placement: "translate(41.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U08-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-167.2714)"
    placement: "translate(43.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U08-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-162.1884)"
    placement: "translate(43.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U08-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-173.5664)"
    placement: "translate(45.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U08-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-170.8880)"
    placement: "translate(45.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U08-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9793)"
    placement: "translate(47.0000, 2.6250, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F4-U08-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9706)"
    placement: "translate(47.0000, 7.8750, 11.7000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  B-F4-U01:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-174.1341)"
    placement: "translate(3.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F4-U02:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-157.6115)"
    placement: "translate(9.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F4-U03:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-144.2033)"
    placement: "translate(15.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F4-U04:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-108.9008)"
    placement: "translate(21.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F4-U05:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-113.9959)"
    placement: "translate(27.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F4-U06:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-122.4565)"
    placement: "translate(33.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F4-U07:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-138.0711)"
    placement: "translate(39.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F4-U08:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-167.3740)"
    placement: "translate(45.0000, 11.4050, 11.7250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  P-F5-U01:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-7.9936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(4.4550, 7.7850, 11.8720) * rotate_z(167.6760)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F5-U02:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-11.4936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(10.4550, 7.7850, 11.8720) * rotate_z(149.0960)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F5-U03:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-14.9936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(16.4550, 7.7850, 11.8720) * rotate_z(135.6170)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F5-U04:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-18.4936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(22.4550, 7.7850, 11.8720) * rotate_z(126.3510)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F5-U05:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-21.9936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(28.4550, 7.7850, 11.8720) * rotate_z(119.9021)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F5-U06:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-25.4936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(34.4550, 7.7850, 11.8720) * rotate_z(115.2635)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F5-U07:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-28.9936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(40.4550, 7.7850, 11.8720) * rotate_z(111.8084)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  P-F5-U08:
    kind: pallet
    boxes:
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, -0.4500, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.0000, -0.0220)"}
      - {box: [1.2000, 0.1000, 0.1000], pose: "translate(0.0000, 0.4500, -0.0220)"}
      - {box: [1.2000, 1.0000, 0.0440], pose: "translate(0.0000, 0.0000, 0.0500)"}
      - {box: [1.1000, 0.9000, 0.8000], pose: "translate(0.0000, 0.0000, 0.4720)"}
    mass: 1000 kg
    delivery: "translate(-32.4936, -22.0000, 0.0720) * rotate_z(-90.0000)"
    placement: "translate(46.4100, 7.7850, 11.8720) * rotate_z(109.1705)"
    hold: "translate(-0.0300, 0.0000, 0.0280)"
    colour: "#8b5a2b"
  W-F5-U01-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-176.5083)"
    placement: "translate(1.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-178.4641)"
    placement: "translate(1.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-156.6432)"
    placement: "translate(4.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-169.2549)"
    placement: "translate(4.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-79.4649)"
    placement: "translate(3.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-inner-b:
    kind: wall_panel
    box: [2.8100, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-177.6770)"
    placement: "translate(1.5950, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-141.2469)"
    placement: "translate(7.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-160.5711)"
    placement: "translate(7.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-130.4360)"
    placement: "translate(10.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-152.7209)"
    placement: "translate(10.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-53.2891)"
    placement: "translate(9.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-155.7259)"
    placement: "translate(7.5500, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-122.9243)"
    placement: "translate(13.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-145.8379)"
    placement: "translate(13.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-117.5713)"
    placement: "translate(16.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.9165)"
    placement: "translate(16.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.4544)"
    placement: "translate(15.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-139.1572)"
    placement: "translate(13.5500, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-113.6269)"
    placement: "translate(19.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-134.8702)"
    placement: "translate(19.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-110.6259)"
    placement: "translate(22.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-111.9979)"
    placement: "translate(22.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-28.1989)"
    placement: "translate(21.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-128.0424)"
    placement: "translate(19.5500, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-108.2779)"
    placement: "translate(25.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-114.7199)"
    placement: "translate(25.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-137.5463)"
    placement: "translate(28.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-118.1490)"
    placement: "translate(28.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.3326)"
    placement: "translate(27.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.7538)"
    placement: "translate(25.5500, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-142.5319)"
    placement: "translate(31.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-122.5643)"
    placement: "translate(31.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-148.2824)"
    placement: "translate(34.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-128.3794)"
    placement: "translate(34.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-51.4883)"
    placement: "translate(33.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-131.7728)"
    placement: "translate(31.5500, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-154.8437)"
    placement: "translate(37.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-136.1859)"
    placement: "translate(37.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-162.1915)"
    placement: "translate(40.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-146.7250)"
    placement: "translate(40.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-65.5549)"
    placement: "translate(39.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-145.6057)"
    placement: "translate(37.5500, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-170.1948)"
    placement: "translate(43.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-160.5534)"
    placement: "translate(43.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-178.6012)"
    placement: "translate(46.5000, 0.0900, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-177.1441)"
    placement: "translate(46.5000, 10.4100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-83.5320)"
    placement: "translate(45.0000, 2.7200, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-165.9838)"
    placement: "translate(43.5500, 6.5100, 13.1500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-95.3026)"
    placement: "translate(0.0900, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.9563)"
    placement: "translate(0.0900, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-93.1547)"
    placement: "translate(0.0900, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-U02-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-63.1711)"
    placement: "translate(6.0000, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-U02-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-69.3497)"
    placement: "translate(6.0000, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U01-U02-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-73.2830)"
    placement: "translate(6.0000, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-U03-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-41.9269)"
    placement: "translate(12.0000, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-U03-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-50.3173)"
    placement: "translate(12.0000, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U02-U03-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-56.5271)"
    placement: "translate(12.0000, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-U04-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-30.1567)"
    placement: "translate(18.0000, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-U04-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-37.9437)"
    placement: "translate(18.0000, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U03-U04-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-44.3747)"
    placement: "translate(18.0000, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-U05-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-23.2384)"
    placement: "translate(24.0000, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-U05-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 2.5500) * rotate_z(-29.9526)"
    placement: "translate(24.0000, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U04-U05-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-26.9258)"
    placement: "translate(24.0000, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-U06-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-47.3246)"
    placement: "translate(30.0000, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-U06-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-41.5384)"
    placement: "translate(30.0000, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U05-U06-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-34.4976)"
    placement: "translate(30.0000, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-U07-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-59.1859)"
    placement: "translate(36.0000, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-U07-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-53.8619)"
    placement: "translate(36.0000, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U06-U07-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-46.7298)"
    placement: "translate(36.0000, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-U08-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-74.8410)"
    placement: "translate(42.0000, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-U08-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-71.6497)"
    placement: "translate(42.0000, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U07-U08-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-66.8486)"
    placement: "translate(42.0000, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-92.8463)"
    placement: "translate(47.9100, 1.8733, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-93.4832)"
    placement: "translate(47.9100, 5.2500, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F5-U08-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 2.5500) * rotate_z(-94.4867)"
    placement: "translate(47.9100, 8.6267, 13.1500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  S-F5-U01-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9656)"
    placement: "translate(1.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U01-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(179.9770)"
    placement: "translate(1.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U01-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-169.3729)"
    placement: "translate(3.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U01-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-172.8421)"
    placement: "translate(3.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U01-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.4002)"
    placement: "translate(5.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U01-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-165.8793)"
    placement: "translate(5.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U02-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-150.5724)"
    placement: "translate(7.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U02-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-159.3159)"
    placement: "translate(7.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U02-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-143.0444)"
    placement: "translate(9.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U02-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-153.2731)"
    placement: "translate(9.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U02-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-136.7539)"
    placement: "translate(11.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U02-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-147.8088)"
    placement: "translate(11.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U03-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.5373)"
    placement: "translate(13.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U03-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-142.9288)"
    placement: "translate(13.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U03-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-127.2085)"
    placement: "translate(15.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U03-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-138.6042)"
    placement: "translate(15.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U03-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-123.5972)"
    placement: "translate(17.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U03-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-134.7867)"
    placement: "translate(17.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U04-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-120.5613)"
    placement: "translate(19.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U04-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-131.4206)"
    placement: "translate(19.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U04-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-117.9870)"
    placement: "translate(21.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U04-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-128.4497)"
    placement: "translate(21.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U04-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-115.7849)"
    placement: "translate(23.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U04-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-117.3866)"
    placement: "translate(23.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U05-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.3000) * rotate_z(-113.8850)"
    placement: "translate(25.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U05-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-119.4736)"
    placement: "translate(25.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U05-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.4857)"
    placement: "translate(27.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U05-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-121.8691)"
    placement: "translate(27.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U05-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-134.4963)"
    placement: "translate(29.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U05-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-124.6367)"
    placement: "translate(29.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U06-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-137.8670)"
    placement: "translate(31.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U06-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-127.8538)"
    placement: "translate(31.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U06-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.6386)"
    placement: "translate(33.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U06-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-131.6135)"
    placement: "translate(33.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U06-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-145.8481)"
    placement: "translate(35.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U06-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-136.0236)"
    placement: "translate(35.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U07-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-150.5227)"
    placement: "translate(37.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U07-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-141.2010)"
    placement: "translate(37.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U07-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-155.6709)"
    placement: "translate(39.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U07-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-147.2553)"
    placement: "translate(39.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U07-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-161.2730)"
    placement: "translate(41.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U07-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-154.2571)"
    placement: "translate(41.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U08-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-167.2714)"
    placement: "translate(43.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U08-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-162.1884)"
    placement: "translate(43.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U08-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-173.5664)"
    placement: "translate(45.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U08-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(-170.8880)"
    placement: "translate(45.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U08-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9793)"
    placement: "translate(47.0000, 2.6250, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F5-U08-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.3000) * rotate_z(179.9706)"
    placement: "translate(47.0000, 7.8750, 14.6000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  B-F5-U01:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-174.1341)"
    placement: "translate(3.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F5-U02:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-157.6115)"
    placement: "translate(9.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F5-U03:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(1.0064, -20.0000, 1.2750) * rotate_z(-144.2033)"
    placement: "translate(15.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F5-U04:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-108.9008)"
    placement: "translate(21.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F5-U05:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-113.9959)"
    placement: "translate(27.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F5-U06:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-122.4565)"
    placement: "translate(33.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F5-U07:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-138.0711)"
    placement: "translate(39.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F5-U08:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(46.9936, 32.3050, 1.2750) * rotate_z(-167.3740)"
    placement: "translate(45.0000, 11.4050, 14.6250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
agents:
  crane-1:
    robot: "../../../robots/tower-crane.robot.yaml"
    behaviour: "../../../behaviours/tower-crane.site.motion"
    placement: "translate(1.0064, -8.0000, 0.0000)"
    initial: {theta: -90.0000, x: 12.0000, z: 30.0000}
    home: "translate(1.0064, -20.0000, 30.0000)"
    go_home: after_each_task
    hourly_cost: 25000
  crane-2:
    robot: "../../../robots/tower-crane.robot.yaml"
    behaviour: "../../../behaviours/tower-crane.site.motion"
    placement: "translate(46.9936, 20.3050, 0.0000)"
    configure: {height: 56.0000 m}
    initial: {theta: 90.0000, x: 12.0000, z: 30.0000}
    home: "translate(46.9936, 32.3050, 30.0000)"
    go_home: after_each_task
    hourly_cost: 25000
  tow-1:
    robot: "../../../robots/tow-motor.robot.yaml"
    behaviour: "../../../behaviours/tow-motor.motion"
    placement: "translate(-38.4936, -10.0000, 0.0000)"
    home: "translate(-36.6436, -10.0000, 0.3000)"
    hourly_cost: 6000
  crew-a:
    crew: 4
    hourly_cost: 4500
  crew-b:
    crew: 3
    hourly_cost: 4500
keep_out:
  office-zone: {box: [10.0000, 7.0000, 20.0000], pose: "translate(23.0064, -16.0000, 10.0000)", active: always}
  grouting-F1: {box: [48.0000, 10.5000, 4.0000], pose: "translate(24.0000, 5.2500, 2.2000)", during: [G-F1]}
  grouting-F2: {box: [48.0000, 10.5000, 4.0000], pose: "translate(24.0000, 5.2500, 5.1000)", during: [G-F2]}
  grouting-F3: {box: [48.0000, 10.5000, 4.0000], pose: "translate(24.0000, 5.2500, 8.0000)", during: [G-F3]}
  grouting-F4: {box: [48.0000, 10.5000, 4.0000], pose: "translate(24.0000, 5.2500, 10.9000)", during: [G-F4]}
  grouting-F5: {box: [48.0000, 10.5000, 4.0000], pose: "translate(24.0000, 5.2500, 13.8000)", during: [G-F5]}
tasks:
  - id: T-P-F2-U01-stage
    component: P-F2-U01
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
  - id: T-P-F2-U02-stage
    component: P-F2-U02
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U01-stage]
  - id: T-P-F2-U03-stage
    component: P-F2-U03
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U02-stage]
  - id: T-P-F2-U04-stage
    component: P-F2-U04
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U03-stage]
  - id: T-P-F2-U05-stage
    component: P-F2-U05
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U04-stage]
  - id: T-P-F2-U06-stage
    component: P-F2-U06
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U05-stage]
  - id: T-P-F2-U07-stage
    component: P-F2-U07
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U06-stage]
  - id: T-P-F2-U08-stage
    component: P-F2-U08
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U07-stage]
  - id: T-W-F1-U05-front-b
    component: W-F1-U05-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-inner-a
    component: W-F1-U05-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-U05-2
    component: W-F1-U04-U05-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-back-b
    component: W-F1-U04-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-back-a
    component: W-F1-U04-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-front-a
    component: W-F1-U05-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-U05-3
    component: W-F1-U04-U05-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-inner-b
    component: W-F1-U05-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-front-a
    component: W-F1-U06-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-U06-1
    component: W-F1-U05-U06-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-U05-1
    component: W-F1-U04-U05-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-back-b
    component: W-F1-U03-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-U04-3
    component: W-F1-U03-U04-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-front-b
    component: W-F1-U06-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-back-a
    component: W-F1-U05-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-inner-b
    component: W-F1-U04-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-front-b
    component: W-F1-U04-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-U06-2
    component: W-F1-U05-U06-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-inner-a
    component: W-F1-U04-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-inner-a
    component: W-F1-U06-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-front-a
    component: W-F1-U07-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-back-a
    component: W-F1-U03-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-U04-2
    component: W-F1-U03-U04-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-U07-1
    component: W-F1-U06-U07-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-front-b
    component: W-F1-U07-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-back-b
    component: W-F1-U05-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-back-b
    component: W-F1-U02-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-inner-b
    component: W-F1-U06-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U05-U06-3
    component: W-F1-U05-U06-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-front-a
    component: W-F1-U08-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-front-b
    component: W-F1-U08-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U04-front-a
    component: W-F1-U04-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-U03-3
    component: W-F1-U02-U03-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-U04-1
    component: W-F1-U03-U04-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-back-a
    component: W-F1-U02-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-inner-a
    component: W-F1-U07-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-inner-b
    component: W-F1-U03-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-U08-1
    component: W-F1-U07-U08-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-back-b
    component: W-F1-U01-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-U07-2
    component: W-F1-U06-U07-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-end-1
    component: W-F1-U08-end-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-back-a
    component: W-F1-U01-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-back-a
    component: W-F1-U06-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-inner-a
    component: W-F1-U08-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-inner-a
    component: W-F1-U03-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-front-b
    component: W-F1-U03-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-U02-3
    component: W-F1-U01-U02-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-U03-2
    component: W-F1-U02-U03-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-inner-b
    component: W-F1-U07-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-end-3
    component: W-F1-U01-end-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-U07-3
    component: W-F1-U06-U07-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U06-back-b
    component: W-F1-U06-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-inner-b
    component: W-F1-U02-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-U08-2
    component: W-F1-U07-U08-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-end-2
    component: W-F1-U08-end-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U03-front-a
    component: W-F1-U03-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-U03-1
    component: W-F1-U02-U03-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-inner-b
    component: W-F1-U01-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-inner-b
    component: W-F1-U08-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-U02-2
    component: W-F1-U01-U02-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-back-a
    component: W-F1-U07-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-inner-a
    component: W-F1-U02-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-end-2
    component: W-F1-U01-end-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-U08-3
    component: W-F1-U07-U08-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-front-b
    component: W-F1-U02-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U07-back-b
    component: W-F1-U07-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-end-3
    component: W-F1-U08-end-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-U02-1
    component: W-F1-U01-U02-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-inner-a
    component: W-F1-U01-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-back-a
    component: W-F1-U08-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-front-a
    component: W-F1-U02-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-end-1
    component: W-F1-U01-end-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U08-back-b
    component: W-F1-U08-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-front-b
    component: W-F1-U01-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-front-a
    component: W-F1-U01-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: G-F1
    crew: crew-b
    duration: 90 min
    after: [T-W-F1-U05-front-b, T-W-F1-U05-inner-a, T-W-F1-U04-U05-2, T-W-F1-U04-back-b, T-W-F1-U04-back-a, T-W-F1-U05-front-a, T-W-F1-U04-U05-3, T-W-F1-U05-inner-b, T-W-F1-U06-front-a, T-W-F1-U05-U06-1, T-W-F1-U04-U05-1, T-W-F1-U03-back-b, T-W-F1-U03-U04-3, T-W-F1-U06-front-b, T-W-F1-U05-back-a, T-W-F1-U04-inner-b, T-W-F1-U04-front-b, T-W-F1-U05-U06-2, T-W-F1-U04-inner-a, T-W-F1-U06-inner-a, T-W-F1-U07-front-a, T-W-F1-U03-back-a, T-W-F1-U03-U04-2, T-W-F1-U06-U07-1, T-W-F1-U07-front-b, T-W-F1-U05-back-b, T-W-F1-U02-back-b, T-W-F1-U06-inner-b, T-W-F1-U05-U06-3, T-W-F1-U08-front-a, T-W-F1-U08-front-b, T-W-F1-U04-front-a, T-W-F1-U02-U03-3, T-W-F1-U03-U04-1, T-W-F1-U02-back-a, T-W-F1-U07-inner-a, T-W-F1-U03-inner-b, T-W-F1-U07-U08-1, T-W-F1-U01-back-b, T-W-F1-U06-U07-2, T-W-F1-U08-end-1, T-W-F1-U01-back-a, T-W-F1-U06-back-a, T-W-F1-U08-inner-a, T-W-F1-U03-inner-a, T-W-F1-U03-front-b, T-W-F1-U01-U02-3, T-W-F1-U02-U03-2, T-W-F1-U07-inner-b, T-W-F1-U01-end-3, T-W-F1-U06-U07-3, T-W-F1-U06-back-b, T-W-F1-U02-inner-b, T-W-F1-U07-U08-2, T-W-F1-U08-end-2, T-W-F1-U03-front-a, T-W-F1-U02-U03-1, T-W-F1-U01-inner-b, T-W-F1-U08-inner-b, T-W-F1-U01-U02-2, T-W-F1-U07-back-a, T-W-F1-U02-inner-a, T-W-F1-U01-end-2, T-W-F1-U07-U08-3, T-W-F1-U02-front-b, T-W-F1-U07-back-b, T-W-F1-U08-end-3, T-W-F1-U01-U02-1, T-W-F1-U01-inner-a, T-W-F1-U08-back-a, T-W-F1-U02-front-a, T-W-F1-U01-end-1, T-W-F1-U08-back-b, T-W-F1-U01-front-b, T-W-F1-U01-front-a]
  - id: T-S-F1-U04-3-2
    component: S-F1-U04-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U05-2-1
    component: S-F1-U05-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U05-1-1
    component: S-F1-U05-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U04-2-2
    component: S-F1-U04-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U05-1-2
    component: S-F1-U05-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U05-3-1
    component: S-F1-U05-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U04-3-1
    component: S-F1-U04-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U04-1-2
    component: S-F1-U04-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U06-1-1
    component: S-F1-U06-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U05-2-2
    component: S-F1-U05-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U04-2-1
    component: S-F1-U04-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U06-2-1
    component: S-F1-U06-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U03-3-2
    component: S-F1-U03-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U05-3-2
    component: S-F1-U05-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U06-3-1
    component: S-F1-U06-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U03-2-2
    component: S-F1-U03-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U04-1-1
    component: S-F1-U04-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U07-1-1
    component: S-F1-U07-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U06-1-2
    component: S-F1-U06-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U03-1-2
    component: S-F1-U03-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U07-2-1
    component: S-F1-U07-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U03-3-1
    component: S-F1-U03-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-3-2
    component: S-F1-U02-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U06-2-2
    component: S-F1-U06-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U07-3-1
    component: S-F1-U07-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U08-1-1
    component: S-F1-U08-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U08-2-1
    component: S-F1-U08-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-2-2
    component: S-F1-U02-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U08-3-1
    component: S-F1-U08-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U03-2-1
    component: S-F1-U03-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U06-3-2
    component: S-F1-U06-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-1-2
    component: S-F1-U02-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-3-2
    component: S-F1-U01-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U03-1-1
    component: S-F1-U03-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-2-2
    component: S-F1-U01-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U07-1-2
    component: S-F1-U07-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-1-2
    component: S-F1-U01-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U07-2-2
    component: S-F1-U07-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-3-1
    component: S-F1-U02-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U07-3-2
    component: S-F1-U07-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-2-1
    component: S-F1-U02-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U08-1-2
    component: S-F1-U08-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U08-2-2
    component: S-F1-U08-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U08-3-2
    component: S-F1-U08-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-1-1
    component: S-F1-U02-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-3-1
    component: S-F1-U01-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-2-1
    component: S-F1-U01-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-1-1
    component: S-F1-U01-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-B-F1-U04
    component: B-F1-U04
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-B-F1-U03
    component: B-F1-U03
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-B-F1-U05
    component: B-F1-U05
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-B-F1-U02
    component: B-F1-U02
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-B-F1-U01
    component: B-F1-U01
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-B-F1-U06
    component: B-F1-U06
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-B-F1-U07
    component: B-F1-U07
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-B-F1-U08
    component: B-F1-U08
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U08
    component: P-F2-U08
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U08-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U07
    component: P-F2-U07
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U07-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U06
    component: P-F2-U06
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U06-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U05
    component: P-F2-U05
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U05-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U04
    component: P-F2-U04
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U04-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U03
    component: P-F2-U03
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U03-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U02
    component: P-F2-U02
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U02-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F2-U01
    component: P-F2-U01
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F2-U01-stage, T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1]
  - id: T-P-F3-U01-stage
    component: P-F3-U01
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F2-U01]
  - id: T-P-F3-U02-stage
    component: P-F3-U02
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U01-stage, T-P-F2-U02]
  - id: T-P-F3-U03-stage
    component: P-F3-U03
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U02-stage, T-P-F2-U03]
  - id: T-P-F3-U04-stage
    component: P-F3-U04
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U03-stage, T-P-F2-U04]
  - id: T-P-F3-U05-stage
    component: P-F3-U05
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U04-stage, T-P-F2-U05]
  - id: T-P-F3-U06-stage
    component: P-F3-U06
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U05-stage, T-P-F2-U06]
  - id: T-P-F3-U07-stage
    component: P-F3-U07
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U06-stage, T-P-F2-U07]
  - id: T-P-F3-U08-stage
    component: P-F3-U08
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U07-stage, T-P-F2-U08]
  - id: T-W-F2-U05-front-b
    component: W-F2-U05-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-inner-a
    component: W-F2-U05-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-U05-2
    component: W-F2-U04-U05-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-back-b
    component: W-F2-U04-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-back-a
    component: W-F2-U04-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-front-a
    component: W-F2-U05-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-U05-3
    component: W-F2-U04-U05-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-inner-b
    component: W-F2-U05-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-front-a
    component: W-F2-U06-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-U06-1
    component: W-F2-U05-U06-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-U05-1
    component: W-F2-U04-U05-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-back-b
    component: W-F2-U03-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-U04-3
    component: W-F2-U03-U04-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-front-b
    component: W-F2-U06-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-back-a
    component: W-F2-U05-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-inner-b
    component: W-F2-U04-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-front-b
    component: W-F2-U04-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-U06-2
    component: W-F2-U05-U06-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-inner-a
    component: W-F2-U04-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-inner-a
    component: W-F2-U06-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-front-a
    component: W-F2-U07-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-back-a
    component: W-F2-U03-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-U04-2
    component: W-F2-U03-U04-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-U07-1
    component: W-F2-U06-U07-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-front-b
    component: W-F2-U07-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-back-b
    component: W-F2-U05-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-back-b
    component: W-F2-U02-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-inner-b
    component: W-F2-U06-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U05-U06-3
    component: W-F2-U05-U06-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-front-a
    component: W-F2-U08-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-front-b
    component: W-F2-U08-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U04-front-a
    component: W-F2-U04-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-U03-3
    component: W-F2-U02-U03-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-U04-1
    component: W-F2-U03-U04-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-back-a
    component: W-F2-U02-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-inner-a
    component: W-F2-U07-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-inner-b
    component: W-F2-U03-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-U08-1
    component: W-F2-U07-U08-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-back-b
    component: W-F2-U01-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-U07-2
    component: W-F2-U06-U07-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-end-1
    component: W-F2-U08-end-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-back-a
    component: W-F2-U01-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-back-a
    component: W-F2-U06-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-inner-a
    component: W-F2-U08-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-inner-a
    component: W-F2-U03-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-front-b
    component: W-F2-U03-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-U02-3
    component: W-F2-U01-U02-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-U03-2
    component: W-F2-U02-U03-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-inner-b
    component: W-F2-U07-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-end-3
    component: W-F2-U01-end-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-U07-3
    component: W-F2-U06-U07-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U06-back-b
    component: W-F2-U06-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-inner-b
    component: W-F2-U02-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-U08-2
    component: W-F2-U07-U08-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-end-2
    component: W-F2-U08-end-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U03-front-a
    component: W-F2-U03-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-U03-1
    component: W-F2-U02-U03-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-inner-b
    component: W-F2-U01-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-inner-b
    component: W-F2-U08-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-U02-2
    component: W-F2-U01-U02-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-back-a
    component: W-F2-U07-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-inner-a
    component: W-F2-U02-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-end-2
    component: W-F2-U01-end-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-U08-3
    component: W-F2-U07-U08-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-front-b
    component: W-F2-U02-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U07-back-b
    component: W-F2-U07-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-end-3
    component: W-F2-U08-end-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-U02-1
    component: W-F2-U01-U02-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-inner-a
    component: W-F2-U01-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-back-a
    component: W-F2-U08-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U02-front-a
    component: W-F2-U02-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-end-1
    component: W-F2-U01-end-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U08-back-b
    component: W-F2-U08-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-front-b
    component: W-F2-U01-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: T-W-F2-U01-front-a
    component: W-F2-U01-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F1-U04-3-2, T-S-F1-U05-2-1, T-S-F1-U05-1-1, T-S-F1-U04-2-2, T-S-F1-U05-1-2, T-S-F1-U05-3-1, T-S-F1-U04-3-1, T-S-F1-U04-1-2, T-S-F1-U06-1-1, T-S-F1-U05-2-2, T-S-F1-U04-2-1, T-S-F1-U06-2-1, T-S-F1-U03-3-2, T-S-F1-U05-3-2, T-S-F1-U06-3-1, T-S-F1-U03-2-2, T-S-F1-U04-1-1, T-S-F1-U07-1-1, T-S-F1-U06-1-2, T-S-F1-U03-1-2, T-S-F1-U07-2-1, T-S-F1-U03-3-1, T-S-F1-U02-3-2, T-S-F1-U06-2-2, T-S-F1-U07-3-1, T-S-F1-U08-1-1, T-S-F1-U08-2-1, T-S-F1-U02-2-2, T-S-F1-U08-3-1, T-S-F1-U03-2-1, T-S-F1-U06-3-2, T-S-F1-U02-1-2, T-S-F1-U01-3-2, T-S-F1-U03-1-1, T-S-F1-U01-2-2, T-S-F1-U07-1-2, T-S-F1-U01-1-2, T-S-F1-U07-2-2, T-S-F1-U02-3-1, T-S-F1-U07-3-2, T-S-F1-U02-2-1, T-S-F1-U08-1-2, T-S-F1-U08-2-2, T-S-F1-U08-3-2, T-S-F1-U02-1-1, T-S-F1-U01-3-1, T-S-F1-U01-2-1, T-S-F1-U01-1-1, T-B-F1-U04, T-B-F1-U03, T-B-F1-U05, T-B-F1-U02, T-B-F1-U01, T-B-F1-U06, T-B-F1-U07, T-B-F1-U08, T-P-F2-U08, T-P-F2-U07, T-P-F2-U06, T-P-F2-U05, T-P-F2-U04, T-P-F2-U03, T-P-F2-U02, T-P-F2-U01]
  - id: G-F2
    crew: crew-b
    duration: 90 min
    after: [T-W-F2-U05-front-b, T-W-F2-U05-inner-a, T-W-F2-U04-U05-2, T-W-F2-U04-back-b, T-W-F2-U04-back-a, T-W-F2-U05-front-a, T-W-F2-U04-U05-3, T-W-F2-U05-inner-b, T-W-F2-U06-front-a, T-W-F2-U05-U06-1, T-W-F2-U04-U05-1, T-W-F2-U03-back-b, T-W-F2-U03-U04-3, T-W-F2-U06-front-b, T-W-F2-U05-back-a, T-W-F2-U04-inner-b, T-W-F2-U04-front-b, T-W-F2-U05-U06-2, T-W-F2-U04-inner-a, T-W-F2-U06-inner-a, T-W-F2-U07-front-a, T-W-F2-U03-back-a, T-W-F2-U03-U04-2, T-W-F2-U06-U07-1, T-W-F2-U07-front-b, T-W-F2-U05-back-b, T-W-F2-U02-back-b, T-W-F2-U06-inner-b, T-W-F2-U05-U06-3, T-W-F2-U08-front-a, T-W-F2-U08-front-b, T-W-F2-U04-front-a, T-W-F2-U02-U03-3, T-W-F2-U03-U04-1, T-W-F2-U02-back-a, T-W-F2-U07-inner-a, T-W-F2-U03-inner-b, T-W-F2-U07-U08-1, T-W-F2-U01-back-b, T-W-F2-U06-U07-2, T-W-F2-U08-end-1, T-W-F2-U01-back-a, T-W-F2-U06-back-a, T-W-F2-U08-inner-a, T-W-F2-U03-inner-a, T-W-F2-U03-front-b, T-W-F2-U01-U02-3, T-W-F2-U02-U03-2, T-W-F2-U07-inner-b, T-W-F2-U01-end-3, T-W-F2-U06-U07-3, T-W-F2-U06-back-b, T-W-F2-U02-inner-b, T-W-F2-U07-U08-2, T-W-F2-U08-end-2, T-W-F2-U03-front-a, T-W-F2-U02-U03-1, T-W-F2-U01-inner-b, T-W-F2-U08-inner-b, T-W-F2-U01-U02-2, T-W-F2-U07-back-a, T-W-F2-U02-inner-a, T-W-F2-U01-end-2, T-W-F2-U07-U08-3, T-W-F2-U02-front-b, T-W-F2-U07-back-b, T-W-F2-U08-end-3, T-W-F2-U01-U02-1, T-W-F2-U01-inner-a, T-W-F2-U08-back-a, T-W-F2-U02-front-a, T-W-F2-U01-end-1, T-W-F2-U08-back-b, T-W-F2-U01-front-b, T-W-F2-U01-front-a]
  - id: T-S-F2-U04-3-2
    component: S-F2-U04-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U05-2-1
    component: S-F2-U05-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U05-1-1
    component: S-F2-U05-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U04-2-2
    component: S-F2-U04-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U05-1-2
    component: S-F2-U05-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U05-3-1
    component: S-F2-U05-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U04-3-1
    component: S-F2-U04-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U04-1-2
    component: S-F2-U04-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U06-1-1
    component: S-F2-U06-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U05-2-2
    component: S-F2-U05-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U04-2-1
    component: S-F2-U04-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U06-2-1
    component: S-F2-U06-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U03-3-2
    component: S-F2-U03-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U05-3-2
    component: S-F2-U05-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U06-3-1
    component: S-F2-U06-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U03-2-2
    component: S-F2-U03-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U04-1-1
    component: S-F2-U04-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U07-1-1
    component: S-F2-U07-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U06-1-2
    component: S-F2-U06-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U03-1-2
    component: S-F2-U03-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U07-2-1
    component: S-F2-U07-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U03-3-1
    component: S-F2-U03-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U02-3-2
    component: S-F2-U02-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U06-2-2
    component: S-F2-U06-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U07-3-1
    component: S-F2-U07-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U08-1-1
    component: S-F2-U08-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U08-2-1
    component: S-F2-U08-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U02-2-2
    component: S-F2-U02-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U08-3-1
    component: S-F2-U08-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U03-2-1
    component: S-F2-U03-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U06-3-2
    component: S-F2-U06-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U02-1-2
    component: S-F2-U02-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U01-3-2
    component: S-F2-U01-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U03-1-1
    component: S-F2-U03-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U01-2-2
    component: S-F2-U01-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U07-1-2
    component: S-F2-U07-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U01-1-2
    component: S-F2-U01-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U07-2-2
    component: S-F2-U07-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U02-3-1
    component: S-F2-U02-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U07-3-2
    component: S-F2-U07-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U02-2-1
    component: S-F2-U02-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U08-1-2
    component: S-F2-U08-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U08-2-2
    component: S-F2-U08-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U08-3-2
    component: S-F2-U08-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U02-1-1
    component: S-F2-U02-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U01-3-1
    component: S-F2-U01-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U01-2-1
    component: S-F2-U01-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-S-F2-U01-1-1
    component: S-F2-U01-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F2]
  - id: T-B-F2-U04
    component: B-F2-U04
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-B-F2-U03
    component: B-F2-U03
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-B-F2-U05
    component: B-F2-U05
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-B-F2-U02
    component: B-F2-U02
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-B-F2-U01
    component: B-F2-U01
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-B-F2-U06
    component: B-F2-U06
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-B-F2-U07
    component: B-F2-U07
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-B-F2-U08
    component: B-F2-U08
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U08
    component: P-F3-U08
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U08-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U07
    component: P-F3-U07
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U07-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U06
    component: P-F3-U06
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U06-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U05
    component: P-F3-U05
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U05-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U04
    component: P-F3-U04
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U04-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U03
    component: P-F3-U03
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U03-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U02
    component: P-F3-U02
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U02-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F3-U01
    component: P-F3-U01
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F3-U01-stage, T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1]
  - id: T-P-F4-U01-stage
    component: P-F4-U01
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F3-U01]
  - id: T-P-F4-U02-stage
    component: P-F4-U02
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U01-stage, T-P-F3-U02]
  - id: T-P-F4-U03-stage
    component: P-F4-U03
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U02-stage, T-P-F3-U03]
  - id: T-P-F4-U04-stage
    component: P-F4-U04
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U03-stage, T-P-F3-U04]
  - id: T-P-F4-U05-stage
    component: P-F4-U05
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U04-stage, T-P-F3-U05]
  - id: T-P-F4-U06-stage
    component: P-F4-U06
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U05-stage, T-P-F3-U06]
  - id: T-P-F4-U07-stage
    component: P-F4-U07
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U06-stage, T-P-F3-U07]
  - id: T-P-F4-U08-stage
    component: P-F4-U08
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U07-stage, T-P-F3-U08]
  - id: T-W-F3-U05-front-b
    component: W-F3-U05-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-inner-a
    component: W-F3-U05-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-U05-2
    component: W-F3-U04-U05-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-back-b
    component: W-F3-U04-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-back-a
    component: W-F3-U04-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-front-a
    component: W-F3-U05-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-U05-3
    component: W-F3-U04-U05-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-inner-b
    component: W-F3-U05-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-front-a
    component: W-F3-U06-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-U06-1
    component: W-F3-U05-U06-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-U05-1
    component: W-F3-U04-U05-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-back-b
    component: W-F3-U03-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-U04-3
    component: W-F3-U03-U04-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-front-b
    component: W-F3-U06-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-back-a
    component: W-F3-U05-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-inner-b
    component: W-F3-U04-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-front-b
    component: W-F3-U04-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-U06-2
    component: W-F3-U05-U06-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-inner-a
    component: W-F3-U04-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-inner-a
    component: W-F3-U06-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-front-a
    component: W-F3-U07-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-back-a
    component: W-F3-U03-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-U04-2
    component: W-F3-U03-U04-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-U07-1
    component: W-F3-U06-U07-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-front-b
    component: W-F3-U07-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-back-b
    component: W-F3-U05-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-back-b
    component: W-F3-U02-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-inner-b
    component: W-F3-U06-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U05-U06-3
    component: W-F3-U05-U06-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-front-a
    component: W-F3-U08-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-front-b
    component: W-F3-U08-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U04-front-a
    component: W-F3-U04-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-U03-3
    component: W-F3-U02-U03-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-U04-1
    component: W-F3-U03-U04-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-back-a
    component: W-F3-U02-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-inner-a
    component: W-F3-U07-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-inner-b
    component: W-F3-U03-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-U08-1
    component: W-F3-U07-U08-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-back-b
    component: W-F3-U01-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-U07-2
    component: W-F3-U06-U07-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-end-1
    component: W-F3-U08-end-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-back-a
    component: W-F3-U01-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-back-a
    component: W-F3-U06-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-inner-a
    component: W-F3-U08-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-inner-a
    component: W-F3-U03-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-front-b
    component: W-F3-U03-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-U02-3
    component: W-F3-U01-U02-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-U03-2
    component: W-F3-U02-U03-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-inner-b
    component: W-F3-U07-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-end-3
    component: W-F3-U01-end-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-U07-3
    component: W-F3-U06-U07-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U06-back-b
    component: W-F3-U06-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-inner-b
    component: W-F3-U02-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-U08-2
    component: W-F3-U07-U08-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-end-2
    component: W-F3-U08-end-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U03-front-a
    component: W-F3-U03-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-U03-1
    component: W-F3-U02-U03-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-inner-b
    component: W-F3-U01-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-inner-b
    component: W-F3-U08-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-U02-2
    component: W-F3-U01-U02-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-back-a
    component: W-F3-U07-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-inner-a
    component: W-F3-U02-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-end-2
    component: W-F3-U01-end-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-U08-3
    component: W-F3-U07-U08-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-front-b
    component: W-F3-U02-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U07-back-b
    component: W-F3-U07-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-end-3
    component: W-F3-U08-end-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-U02-1
    component: W-F3-U01-U02-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-inner-a
    component: W-F3-U01-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-back-a
    component: W-F3-U08-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U02-front-a
    component: W-F3-U02-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-end-1
    component: W-F3-U01-end-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U08-back-b
    component: W-F3-U08-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-front-b
    component: W-F3-U01-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: T-W-F3-U01-front-a
    component: W-F3-U01-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F2-U04-3-2, T-S-F2-U05-2-1, T-S-F2-U05-1-1, T-S-F2-U04-2-2, T-S-F2-U05-1-2, T-S-F2-U05-3-1, T-S-F2-U04-3-1, T-S-F2-U04-1-2, T-S-F2-U06-1-1, T-S-F2-U05-2-2, T-S-F2-U04-2-1, T-S-F2-U06-2-1, T-S-F2-U03-3-2, T-S-F2-U05-3-2, T-S-F2-U06-3-1, T-S-F2-U03-2-2, T-S-F2-U04-1-1, T-S-F2-U07-1-1, T-S-F2-U06-1-2, T-S-F2-U03-1-2, T-S-F2-U07-2-1, T-S-F2-U03-3-1, T-S-F2-U02-3-2, T-S-F2-U06-2-2, T-S-F2-U07-3-1, T-S-F2-U08-1-1, T-S-F2-U08-2-1, T-S-F2-U02-2-2, T-S-F2-U08-3-1, T-S-F2-U03-2-1, T-S-F2-U06-3-2, T-S-F2-U02-1-2, T-S-F2-U01-3-2, T-S-F2-U03-1-1, T-S-F2-U01-2-2, T-S-F2-U07-1-2, T-S-F2-U01-1-2, T-S-F2-U07-2-2, T-S-F2-U02-3-1, T-S-F2-U07-3-2, T-S-F2-U02-2-1, T-S-F2-U08-1-2, T-S-F2-U08-2-2, T-S-F2-U08-3-2, T-S-F2-U02-1-1, T-S-F2-U01-3-1, T-S-F2-U01-2-1, T-S-F2-U01-1-1, T-B-F2-U04, T-B-F2-U03, T-B-F2-U05, T-B-F2-U02, T-B-F2-U01, T-B-F2-U06, T-B-F2-U07, T-B-F2-U08, T-P-F3-U08, T-P-F3-U07, T-P-F3-U06, T-P-F3-U05, T-P-F3-U04, T-P-F3-U03, T-P-F3-U02, T-P-F3-U01]
  - id: G-F3
    crew: crew-b
    duration: 90 min
    after: [T-W-F3-U05-front-b, T-W-F3-U05-inner-a, T-W-F3-U04-U05-2, T-W-F3-U04-back-b, T-W-F3-U04-back-a, T-W-F3-U05-front-a, T-W-F3-U04-U05-3, T-W-F3-U05-inner-b, T-W-F3-U06-front-a, T-W-F3-U05-U06-1, T-W-F3-U04-U05-1, T-W-F3-U03-back-b, T-W-F3-U03-U04-3, T-W-F3-U06-front-b, T-W-F3-U05-back-a, T-W-F3-U04-inner-b, T-W-F3-U04-front-b, T-W-F3-U05-U06-2, T-W-F3-U04-inner-a, T-W-F3-U06-inner-a, T-W-F3-U07-front-a, T-W-F3-U03-back-a, T-W-F3-U03-U04-2, T-W-F3-U06-U07-1, T-W-F3-U07-front-b, T-W-F3-U05-back-b, T-W-F3-U02-back-b, T-W-F3-U06-inner-b, T-W-F3-U05-U06-3, T-W-F3-U08-front-a, T-W-F3-U08-front-b, T-W-F3-U04-front-a, T-W-F3-U02-U03-3, T-W-F3-U03-U04-1, T-W-F3-U02-back-a, T-W-F3-U07-inner-a, T-W-F3-U03-inner-b, T-W-F3-U07-U08-1, T-W-F3-U01-back-b, T-W-F3-U06-U07-2, T-W-F3-U08-end-1, T-W-F3-U01-back-a, T-W-F3-U06-back-a, T-W-F3-U08-inner-a, T-W-F3-U03-inner-a, T-W-F3-U03-front-b, T-W-F3-U01-U02-3, T-W-F3-U02-U03-2, T-W-F3-U07-inner-b, T-W-F3-U01-end-3, T-W-F3-U06-U07-3, T-W-F3-U06-back-b, T-W-F3-U02-inner-b, T-W-F3-U07-U08-2, T-W-F3-U08-end-2, T-W-F3-U03-front-a, T-W-F3-U02-U03-1, T-W-F3-U01-inner-b, T-W-F3-U08-inner-b, T-W-F3-U01-U02-2, T-W-F3-U07-back-a, T-W-F3-U02-inner-a, T-W-F3-U01-end-2, T-W-F3-U07-U08-3, T-W-F3-U02-front-b, T-W-F3-U07-back-b, T-W-F3-U08-end-3, T-W-F3-U01-U02-1, T-W-F3-U01-inner-a, T-W-F3-U08-back-a, T-W-F3-U02-front-a, T-W-F3-U01-end-1, T-W-F3-U08-back-b, T-W-F3-U01-front-b, T-W-F3-U01-front-a]
  - id: T-S-F3-U04-3-2
    component: S-F3-U04-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U05-2-1
    component: S-F3-U05-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U05-1-1
    component: S-F3-U05-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U04-2-2
    component: S-F3-U04-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U05-1-2
    component: S-F3-U05-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U05-3-1
    component: S-F3-U05-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U04-3-1
    component: S-F3-U04-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U04-1-2
    component: S-F3-U04-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U06-1-1
    component: S-F3-U06-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U05-2-2
    component: S-F3-U05-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U04-2-1
    component: S-F3-U04-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U06-2-1
    component: S-F3-U06-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U03-3-2
    component: S-F3-U03-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U05-3-2
    component: S-F3-U05-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U06-3-1
    component: S-F3-U06-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U03-2-2
    component: S-F3-U03-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U04-1-1
    component: S-F3-U04-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U07-1-1
    component: S-F3-U07-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U06-1-2
    component: S-F3-U06-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U03-1-2
    component: S-F3-U03-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U07-2-1
    component: S-F3-U07-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U03-3-1
    component: S-F3-U03-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U02-3-2
    component: S-F3-U02-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U06-2-2
    component: S-F3-U06-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U07-3-1
    component: S-F3-U07-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U08-1-1
    component: S-F3-U08-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U08-2-1
    component: S-F3-U08-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U02-2-2
    component: S-F3-U02-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U08-3-1
    component: S-F3-U08-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U03-2-1
    component: S-F3-U03-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U06-3-2
    component: S-F3-U06-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U02-1-2
    component: S-F3-U02-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U01-3-2
    component: S-F3-U01-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U03-1-1
    component: S-F3-U03-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U01-2-2
    component: S-F3-U01-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U07-1-2
    component: S-F3-U07-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U01-1-2
    component: S-F3-U01-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U07-2-2
    component: S-F3-U07-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U02-3-1
    component: S-F3-U02-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U07-3-2
    component: S-F3-U07-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U02-2-1
    component: S-F3-U02-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U08-1-2
    component: S-F3-U08-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U08-2-2
    component: S-F3-U08-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U08-3-2
    component: S-F3-U08-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U02-1-1
    component: S-F3-U02-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U01-3-1
    component: S-F3-U01-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U01-2-1
    component: S-F3-U01-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-S-F3-U01-1-1
    component: S-F3-U01-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F3]
  - id: T-B-F3-U04
    component: B-F3-U04
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-B-F3-U03
    component: B-F3-U03
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-B-F3-U05
    component: B-F3-U05
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-B-F3-U02
    component: B-F3-U02
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-B-F3-U01
    component: B-F3-U01
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-B-F3-U06
    component: B-F3-U06
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-B-F3-U07
    component: B-F3-U07
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-B-F3-U08
    component: B-F3-U08
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U08
    component: P-F4-U08
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U08-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U07
    component: P-F4-U07
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U07-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U06
    component: P-F4-U06
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U06-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U05
    component: P-F4-U05
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U05-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U04
    component: P-F4-U04
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U04-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U03
    component: P-F4-U03
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U03-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U02
    component: P-F4-U02
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U02-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F4-U01
    component: P-F4-U01
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F4-U01-stage, T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1]
  - id: T-P-F5-U01-stage
    component: P-F5-U01
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F4-U01]
  - id: T-P-F5-U02-stage
    component: P-F5-U02
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F5-U01-stage, T-P-F4-U02]
  - id: T-P-F5-U03-stage
    component: P-F5-U03
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F5-U02-stage, T-P-F4-U03]
  - id: T-P-F5-U04-stage
    component: P-F5-U04
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F5-U03-stage, T-P-F4-U04]
  - id: T-P-F5-U05-stage
    component: P-F5-U05
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F5-U04-stage, T-P-F4-U05]
  - id: T-P-F5-U06-stage
    component: P-F5-U06
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F5-U05-stage, T-P-F4-U06]
  - id: T-P-F5-U07-stage
    component: P-F5-U07
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F5-U06-stage, T-P-F4-U07]
  - id: T-P-F5-U08-stage
    component: P-F5-U08
    robot: tow-1
    crew: crew-b
    connect: 30 s
    disconnect: 30 s
    place: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    final: false
    after: [T-P-F5-U07-stage, T-P-F4-U08]
  - id: T-W-F4-U05-front-b
    component: W-F4-U05-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-inner-a
    component: W-F4-U05-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-U05-2
    component: W-F4-U04-U05-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-back-b
    component: W-F4-U04-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-back-a
    component: W-F4-U04-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-front-a
    component: W-F4-U05-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-U05-3
    component: W-F4-U04-U05-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-inner-b
    component: W-F4-U05-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-front-a
    component: W-F4-U06-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-U06-1
    component: W-F4-U05-U06-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-U05-1
    component: W-F4-U04-U05-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-back-b
    component: W-F4-U03-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-U04-3
    component: W-F4-U03-U04-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-front-b
    component: W-F4-U06-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-back-a
    component: W-F4-U05-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-inner-b
    component: W-F4-U04-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-front-b
    component: W-F4-U04-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-U06-2
    component: W-F4-U05-U06-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-inner-a
    component: W-F4-U04-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-inner-a
    component: W-F4-U06-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-front-a
    component: W-F4-U07-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-back-a
    component: W-F4-U03-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-U04-2
    component: W-F4-U03-U04-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-U07-1
    component: W-F4-U06-U07-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-front-b
    component: W-F4-U07-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-back-b
    component: W-F4-U05-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-back-b
    component: W-F4-U02-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-inner-b
    component: W-F4-U06-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U05-U06-3
    component: W-F4-U05-U06-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-front-a
    component: W-F4-U08-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-front-b
    component: W-F4-U08-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U04-front-a
    component: W-F4-U04-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-U03-3
    component: W-F4-U02-U03-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-U04-1
    component: W-F4-U03-U04-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-back-a
    component: W-F4-U02-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-inner-a
    component: W-F4-U07-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-inner-b
    component: W-F4-U03-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-U08-1
    component: W-F4-U07-U08-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-back-b
    component: W-F4-U01-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-U07-2
    component: W-F4-U06-U07-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-end-1
    component: W-F4-U08-end-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-back-a
    component: W-F4-U01-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-back-a
    component: W-F4-U06-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-inner-a
    component: W-F4-U08-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-inner-a
    component: W-F4-U03-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-front-b
    component: W-F4-U03-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-U02-3
    component: W-F4-U01-U02-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-U03-2
    component: W-F4-U02-U03-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-inner-b
    component: W-F4-U07-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-end-3
    component: W-F4-U01-end-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-U07-3
    component: W-F4-U06-U07-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U06-back-b
    component: W-F4-U06-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-inner-b
    component: W-F4-U02-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-U08-2
    component: W-F4-U07-U08-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-end-2
    component: W-F4-U08-end-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U03-front-a
    component: W-F4-U03-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-U03-1
    component: W-F4-U02-U03-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-inner-b
    component: W-F4-U01-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-inner-b
    component: W-F4-U08-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-U02-2
    component: W-F4-U01-U02-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-back-a
    component: W-F4-U07-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-inner-a
    component: W-F4-U02-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-end-2
    component: W-F4-U01-end-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-U08-3
    component: W-F4-U07-U08-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-front-b
    component: W-F4-U02-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U07-back-b
    component: W-F4-U07-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-end-3
    component: W-F4-U08-end-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-U02-1
    component: W-F4-U01-U02-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-inner-a
    component: W-F4-U01-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-back-a
    component: W-F4-U08-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U02-front-a
    component: W-F4-U02-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-end-1
    component: W-F4-U01-end-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U08-back-b
    component: W-F4-U08-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-front-b
    component: W-F4-U01-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: T-W-F4-U01-front-a
    component: W-F4-U01-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F3-U04-3-2, T-S-F3-U05-2-1, T-S-F3-U05-1-1, T-S-F3-U04-2-2, T-S-F3-U05-1-2, T-S-F3-U05-3-1, T-S-F3-U04-3-1, T-S-F3-U04-1-2, T-S-F3-U06-1-1, T-S-F3-U05-2-2, T-S-F3-U04-2-1, T-S-F3-U06-2-1, T-S-F3-U03-3-2, T-S-F3-U05-3-2, T-S-F3-U06-3-1, T-S-F3-U03-2-2, T-S-F3-U04-1-1, T-S-F3-U07-1-1, T-S-F3-U06-1-2, T-S-F3-U03-1-2, T-S-F3-U07-2-1, T-S-F3-U03-3-1, T-S-F3-U02-3-2, T-S-F3-U06-2-2, T-S-F3-U07-3-1, T-S-F3-U08-1-1, T-S-F3-U08-2-1, T-S-F3-U02-2-2, T-S-F3-U08-3-1, T-S-F3-U03-2-1, T-S-F3-U06-3-2, T-S-F3-U02-1-2, T-S-F3-U01-3-2, T-S-F3-U03-1-1, T-S-F3-U01-2-2, T-S-F3-U07-1-2, T-S-F3-U01-1-2, T-S-F3-U07-2-2, T-S-F3-U02-3-1, T-S-F3-U07-3-2, T-S-F3-U02-2-1, T-S-F3-U08-1-2, T-S-F3-U08-2-2, T-S-F3-U08-3-2, T-S-F3-U02-1-1, T-S-F3-U01-3-1, T-S-F3-U01-2-1, T-S-F3-U01-1-1, T-B-F3-U04, T-B-F3-U03, T-B-F3-U05, T-B-F3-U02, T-B-F3-U01, T-B-F3-U06, T-B-F3-U07, T-B-F3-U08, T-P-F4-U08, T-P-F4-U07, T-P-F4-U06, T-P-F4-U05, T-P-F4-U04, T-P-F4-U03, T-P-F4-U02, T-P-F4-U01]
  - id: G-F4
    crew: crew-b
    duration: 90 min
    after: [T-W-F4-U05-front-b, T-W-F4-U05-inner-a, T-W-F4-U04-U05-2, T-W-F4-U04-back-b, T-W-F4-U04-back-a, T-W-F4-U05-front-a, T-W-F4-U04-U05-3, T-W-F4-U05-inner-b, T-W-F4-U06-front-a, T-W-F4-U05-U06-1, T-W-F4-U04-U05-1, T-W-F4-U03-back-b, T-W-F4-U03-U04-3, T-W-F4-U06-front-b, T-W-F4-U05-back-a, T-W-F4-U04-inner-b, T-W-F4-U04-front-b, T-W-F4-U05-U06-2, T-W-F4-U04-inner-a, T-W-F4-U06-inner-a, T-W-F4-U07-front-a, T-W-F4-U03-back-a, T-W-F4-U03-U04-2, T-W-F4-U06-U07-1, T-W-F4-U07-front-b, T-W-F4-U05-back-b, T-W-F4-U02-back-b, T-W-F4-U06-inner-b, T-W-F4-U05-U06-3, T-W-F4-U08-front-a, T-W-F4-U08-front-b, T-W-F4-U04-front-a, T-W-F4-U02-U03-3, T-W-F4-U03-U04-1, T-W-F4-U02-back-a, T-W-F4-U07-inner-a, T-W-F4-U03-inner-b, T-W-F4-U07-U08-1, T-W-F4-U01-back-b, T-W-F4-U06-U07-2, T-W-F4-U08-end-1, T-W-F4-U01-back-a, T-W-F4-U06-back-a, T-W-F4-U08-inner-a, T-W-F4-U03-inner-a, T-W-F4-U03-front-b, T-W-F4-U01-U02-3, T-W-F4-U02-U03-2, T-W-F4-U07-inner-b, T-W-F4-U01-end-3, T-W-F4-U06-U07-3, T-W-F4-U06-back-b, T-W-F4-U02-inner-b, T-W-F4-U07-U08-2, T-W-F4-U08-end-2, T-W-F4-U03-front-a, T-W-F4-U02-U03-1, T-W-F4-U01-inner-b, T-W-F4-U08-inner-b, T-W-F4-U01-U02-2, T-W-F4-U07-back-a, T-W-F4-U02-inner-a, T-W-F4-U01-end-2, T-W-F4-U07-U08-3, T-W-F4-U02-front-b, T-W-F4-U07-back-b, T-W-F4-U08-end-3, T-W-F4-U01-U02-1, T-W-F4-U01-inner-a, T-W-F4-U08-back-a, T-W-F4-U02-front-a, T-W-F4-U01-end-1, T-W-F4-U08-back-b, T-W-F4-U01-front-b, T-W-F4-U01-front-a]
  - id: T-S-F4-U04-3-2
    component: S-F4-U04-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U05-2-1
    component: S-F4-U05-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U05-1-1
    component: S-F4-U05-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U04-2-2
    component: S-F4-U04-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U05-1-2
    component: S-F4-U05-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U05-3-1
    component: S-F4-U05-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U04-3-1
    component: S-F4-U04-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U04-1-2
    component: S-F4-U04-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U06-1-1
    component: S-F4-U06-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U05-2-2
    component: S-F4-U05-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U04-2-1
    component: S-F4-U04-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U06-2-1
    component: S-F4-U06-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U03-3-2
    component: S-F4-U03-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U05-3-2
    component: S-F4-U05-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U06-3-1
    component: S-F4-U06-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U03-2-2
    component: S-F4-U03-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U04-1-1
    component: S-F4-U04-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U07-1-1
    component: S-F4-U07-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U06-1-2
    component: S-F4-U06-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U03-1-2
    component: S-F4-U03-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U07-2-1
    component: S-F4-U07-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U03-3-1
    component: S-F4-U03-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U02-3-2
    component: S-F4-U02-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U06-2-2
    component: S-F4-U06-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U07-3-1
    component: S-F4-U07-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U08-1-1
    component: S-F4-U08-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U08-2-1
    component: S-F4-U08-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U02-2-2
    component: S-F4-U02-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U08-3-1
    component: S-F4-U08-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U03-2-1
    component: S-F4-U03-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U06-3-2
    component: S-F4-U06-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U02-1-2
    component: S-F4-U02-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U01-3-2
    component: S-F4-U01-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U03-1-1
    component: S-F4-U03-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U01-2-2
    component: S-F4-U01-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U07-1-2
    component: S-F4-U07-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U01-1-2
    component: S-F4-U01-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U07-2-2
    component: S-F4-U07-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U02-3-1
    component: S-F4-U02-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U07-3-2
    component: S-F4-U07-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U02-2-1
    component: S-F4-U02-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U08-1-2
    component: S-F4-U08-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U08-2-2
    component: S-F4-U08-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U08-3-2
    component: S-F4-U08-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U02-1-1
    component: S-F4-U02-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U01-3-1
    component: S-F4-U01-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U01-2-1
    component: S-F4-U01-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-S-F4-U01-1-1
    component: S-F4-U01-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F4]
  - id: T-B-F4-U04
    component: B-F4-U04
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-B-F4-U03
    component: B-F4-U03
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-B-F4-U05
    component: B-F4-U05
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-B-F4-U02
    component: B-F4-U02
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-B-F4-U01
    component: B-F4-U01
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-B-F4-U06
    component: B-F4-U06
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-B-F4-U07
    component: B-F4-U07
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-B-F4-U08
    component: B-F4-U08
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U08
    component: P-F5-U08
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-32.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U08-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U07
    component: P-F5-U07
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-28.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U07-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U06
    component: P-F5-U06
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-25.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U06-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U05
    component: P-F5-U05
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-21.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U05-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U04
    component: P-F5-U04
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-18.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U04-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U03
    component: P-F5-U03
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-14.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U03-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U02
    component: P-F5-U02
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-11.4936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U02-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-P-F5-U01
    component: P-F5-U01
    robot: crane-1
    crew: crew-a
    connect: 1 min
    disconnect: 1 min
    pick: "translate(-7.9936, -8.0000, 0.0720) * rotate_z(-90.0000)"
    hold: "translate(0.0000, 0.0000, 0.8720)"
    after: [T-P-F5-U01-stage, T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1]
  - id: T-W-F5-U05-front-b
    component: W-F5-U05-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-inner-a
    component: W-F5-U05-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-U05-2
    component: W-F5-U04-U05-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-back-b
    component: W-F5-U04-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-back-a
    component: W-F5-U04-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-front-a
    component: W-F5-U05-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-U05-3
    component: W-F5-U04-U05-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-inner-b
    component: W-F5-U05-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-front-a
    component: W-F5-U06-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-U06-1
    component: W-F5-U05-U06-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-U05-1
    component: W-F5-U04-U05-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-back-b
    component: W-F5-U03-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-U04-3
    component: W-F5-U03-U04-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-front-b
    component: W-F5-U06-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-back-a
    component: W-F5-U05-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-inner-b
    component: W-F5-U04-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-front-b
    component: W-F5-U04-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-U06-2
    component: W-F5-U05-U06-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-inner-a
    component: W-F5-U04-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-inner-a
    component: W-F5-U06-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-front-a
    component: W-F5-U07-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-back-a
    component: W-F5-U03-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-U04-2
    component: W-F5-U03-U04-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-U07-1
    component: W-F5-U06-U07-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-front-b
    component: W-F5-U07-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-back-b
    component: W-F5-U05-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-back-b
    component: W-F5-U02-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-inner-b
    component: W-F5-U06-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U05-U06-3
    component: W-F5-U05-U06-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-front-a
    component: W-F5-U08-front-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-front-b
    component: W-F5-U08-front-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U04-front-a
    component: W-F5-U04-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-U03-3
    component: W-F5-U02-U03-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-U04-1
    component: W-F5-U03-U04-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-back-a
    component: W-F5-U02-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-inner-a
    component: W-F5-U07-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-inner-b
    component: W-F5-U03-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-U08-1
    component: W-F5-U07-U08-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-back-b
    component: W-F5-U01-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-U07-2
    component: W-F5-U06-U07-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-end-1
    component: W-F5-U08-end-1
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-back-a
    component: W-F5-U01-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-back-a
    component: W-F5-U06-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-inner-a
    component: W-F5-U08-inner-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-inner-a
    component: W-F5-U03-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-front-b
    component: W-F5-U03-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-U02-3
    component: W-F5-U01-U02-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-U03-2
    component: W-F5-U02-U03-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-inner-b
    component: W-F5-U07-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-end-3
    component: W-F5-U01-end-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-U07-3
    component: W-F5-U06-U07-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U06-back-b
    component: W-F5-U06-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-inner-b
    component: W-F5-U02-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-U08-2
    component: W-F5-U07-U08-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-end-2
    component: W-F5-U08-end-2
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U03-front-a
    component: W-F5-U03-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-U03-1
    component: W-F5-U02-U03-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-inner-b
    component: W-F5-U01-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-inner-b
    component: W-F5-U08-inner-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-U02-2
    component: W-F5-U01-U02-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-back-a
    component: W-F5-U07-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-inner-a
    component: W-F5-U02-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-end-2
    component: W-F5-U01-end-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-U08-3
    component: W-F5-U07-U08-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-front-b
    component: W-F5-U02-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U07-back-b
    component: W-F5-U07-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-end-3
    component: W-F5-U08-end-3
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-U02-1
    component: W-F5-U01-U02-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-inner-a
    component: W-F5-U01-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-back-a
    component: W-F5-U08-back-a
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U02-front-a
    component: W-F5-U02-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-end-1
    component: W-F5-U01-end-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U08-back-b
    component: W-F5-U08-back-b
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-front-b
    component: W-F5-U01-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: T-W-F5-U01-front-a
    component: W-F5-U01-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-S-F4-U04-3-2, T-S-F4-U05-2-1, T-S-F4-U05-1-1, T-S-F4-U04-2-2, T-S-F4-U05-1-2, T-S-F4-U05-3-1, T-S-F4-U04-3-1, T-S-F4-U04-1-2, T-S-F4-U06-1-1, T-S-F4-U05-2-2, T-S-F4-U04-2-1, T-S-F4-U06-2-1, T-S-F4-U03-3-2, T-S-F4-U05-3-2, T-S-F4-U06-3-1, T-S-F4-U03-2-2, T-S-F4-U04-1-1, T-S-F4-U07-1-1, T-S-F4-U06-1-2, T-S-F4-U03-1-2, T-S-F4-U07-2-1, T-S-F4-U03-3-1, T-S-F4-U02-3-2, T-S-F4-U06-2-2, T-S-F4-U07-3-1, T-S-F4-U08-1-1, T-S-F4-U08-2-1, T-S-F4-U02-2-2, T-S-F4-U08-3-1, T-S-F4-U03-2-1, T-S-F4-U06-3-2, T-S-F4-U02-1-2, T-S-F4-U01-3-2, T-S-F4-U03-1-1, T-S-F4-U01-2-2, T-S-F4-U07-1-2, T-S-F4-U01-1-2, T-S-F4-U07-2-2, T-S-F4-U02-3-1, T-S-F4-U07-3-2, T-S-F4-U02-2-1, T-S-F4-U08-1-2, T-S-F4-U08-2-2, T-S-F4-U08-3-2, T-S-F4-U02-1-1, T-S-F4-U01-3-1, T-S-F4-U01-2-1, T-S-F4-U01-1-1, T-B-F4-U04, T-B-F4-U03, T-B-F4-U05, T-B-F4-U02, T-B-F4-U01, T-B-F4-U06, T-B-F4-U07, T-B-F4-U08, T-P-F5-U08, T-P-F5-U07, T-P-F5-U06, T-P-F5-U05, T-P-F5-U04, T-P-F5-U03, T-P-F5-U02, T-P-F5-U01]
  - id: G-F5
    crew: crew-b
    duration: 90 min
    after: [T-W-F5-U05-front-b, T-W-F5-U05-inner-a, T-W-F5-U04-U05-2, T-W-F5-U04-back-b, T-W-F5-U04-back-a, T-W-F5-U05-front-a, T-W-F5-U04-U05-3, T-W-F5-U05-inner-b, T-W-F5-U06-front-a, T-W-F5-U05-U06-1, T-W-F5-U04-U05-1, T-W-F5-U03-back-b, T-W-F5-U03-U04-3, T-W-F5-U06-front-b, T-W-F5-U05-back-a, T-W-F5-U04-inner-b, T-W-F5-U04-front-b, T-W-F5-U05-U06-2, T-W-F5-U04-inner-a, T-W-F5-U06-inner-a, T-W-F5-U07-front-a, T-W-F5-U03-back-a, T-W-F5-U03-U04-2, T-W-F5-U06-U07-1, T-W-F5-U07-front-b, T-W-F5-U05-back-b, T-W-F5-U02-back-b, T-W-F5-U06-inner-b, T-W-F5-U05-U06-3, T-W-F5-U08-front-a, T-W-F5-U08-front-b, T-W-F5-U04-front-a, T-W-F5-U02-U03-3, T-W-F5-U03-U04-1, T-W-F5-U02-back-a, T-W-F5-U07-inner-a, T-W-F5-U03-inner-b, T-W-F5-U07-U08-1, T-W-F5-U01-back-b, T-W-F5-U06-U07-2, T-W-F5-U08-end-1, T-W-F5-U01-back-a, T-W-F5-U06-back-a, T-W-F5-U08-inner-a, T-W-F5-U03-inner-a, T-W-F5-U03-front-b, T-W-F5-U01-U02-3, T-W-F5-U02-U03-2, T-W-F5-U07-inner-b, T-W-F5-U01-end-3, T-W-F5-U06-U07-3, T-W-F5-U06-back-b, T-W-F5-U02-inner-b, T-W-F5-U07-U08-2, T-W-F5-U08-end-2, T-W-F5-U03-front-a, T-W-F5-U02-U03-1, T-W-F5-U01-inner-b, T-W-F5-U08-inner-b, T-W-F5-U01-U02-2, T-W-F5-U07-back-a, T-W-F5-U02-inner-a, T-W-F5-U01-end-2, T-W-F5-U07-U08-3, T-W-F5-U02-front-b, T-W-F5-U07-back-b, T-W-F5-U08-end-3, T-W-F5-U01-U02-1, T-W-F5-U01-inner-a, T-W-F5-U08-back-a, T-W-F5-U02-front-a, T-W-F5-U01-end-1, T-W-F5-U08-back-b, T-W-F5-U01-front-b, T-W-F5-U01-front-a]
  - id: T-S-F5-U04-3-2
    component: S-F5-U04-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U05-2-1
    component: S-F5-U05-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U05-1-1
    component: S-F5-U05-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U04-2-2
    component: S-F5-U04-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U05-1-2
    component: S-F5-U05-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U05-3-1
    component: S-F5-U05-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U04-3-1
    component: S-F5-U04-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U04-1-2
    component: S-F5-U04-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U06-1-1
    component: S-F5-U06-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U05-2-2
    component: S-F5-U05-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U04-2-1
    component: S-F5-U04-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U06-2-1
    component: S-F5-U06-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U03-3-2
    component: S-F5-U03-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U05-3-2
    component: S-F5-U05-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U06-3-1
    component: S-F5-U06-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U03-2-2
    component: S-F5-U03-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U04-1-1
    component: S-F5-U04-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U07-1-1
    component: S-F5-U07-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U06-1-2
    component: S-F5-U06-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U03-1-2
    component: S-F5-U03-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U07-2-1
    component: S-F5-U07-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U03-3-1
    component: S-F5-U03-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U02-3-2
    component: S-F5-U02-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U06-2-2
    component: S-F5-U06-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U07-3-1
    component: S-F5-U07-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U08-1-1
    component: S-F5-U08-1-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U08-2-1
    component: S-F5-U08-2-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U02-2-2
    component: S-F5-U02-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U08-3-1
    component: S-F5-U08-3-1
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U03-2-1
    component: S-F5-U03-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U06-3-2
    component: S-F5-U06-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U02-1-2
    component: S-F5-U02-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U01-3-2
    component: S-F5-U01-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U03-1-1
    component: S-F5-U03-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U01-2-2
    component: S-F5-U01-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U07-1-2
    component: S-F5-U07-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U01-1-2
    component: S-F5-U01-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U07-2-2
    component: S-F5-U07-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U02-3-1
    component: S-F5-U02-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U07-3-2
    component: S-F5-U07-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U02-2-1
    component: S-F5-U02-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U08-1-2
    component: S-F5-U08-1-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U08-2-2
    component: S-F5-U08-2-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U08-3-2
    component: S-F5-U08-3-2
    robot: crane-2
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U02-1-1
    component: S-F5-U02-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U01-3-1
    component: S-F5-U01-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U01-2-1
    component: S-F5-U01-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-S-F5-U01-1-1
    component: S-F5-U01-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F5]
  - id: T-B-F5-U04
    component: B-F5-U04
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]
  - id: T-B-F5-U03
    component: B-F5-U03
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]
  - id: T-B-F5-U05
    component: B-F5-U05
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]
  - id: T-B-F5-U02
    component: B-F5-U02
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]
  - id: T-B-F5-U01
    component: B-F5-U01
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]
  - id: T-B-F5-U06
    component: B-F5-U06
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]
  - id: T-B-F5-U07
    component: B-F5-U07
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]
  - id: T-B-F5-U08
    component: B-F5-U08
    robot: crane-2
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F5-U04-3-2, T-S-F5-U05-2-1, T-S-F5-U05-1-1, T-S-F5-U04-2-2, T-S-F5-U05-1-2, T-S-F5-U05-3-1, T-S-F5-U04-3-1, T-S-F5-U04-1-2, T-S-F5-U06-1-1, T-S-F5-U05-2-2, T-S-F5-U04-2-1, T-S-F5-U06-2-1, T-S-F5-U03-3-2, T-S-F5-U05-3-2, T-S-F5-U06-3-1, T-S-F5-U03-2-2, T-S-F5-U04-1-1, T-S-F5-U07-1-1, T-S-F5-U06-1-2, T-S-F5-U03-1-2, T-S-F5-U07-2-1, T-S-F5-U03-3-1, T-S-F5-U02-3-2, T-S-F5-U06-2-2, T-S-F5-U07-3-1, T-S-F5-U08-1-1, T-S-F5-U08-2-1, T-S-F5-U02-2-2, T-S-F5-U08-3-1, T-S-F5-U03-2-1, T-S-F5-U06-3-2, T-S-F5-U02-1-2, T-S-F5-U01-3-2, T-S-F5-U03-1-1, T-S-F5-U01-2-2, T-S-F5-U07-1-2, T-S-F5-U01-1-2, T-S-F5-U07-2-2, T-S-F5-U02-3-1, T-S-F5-U07-3-2, T-S-F5-U02-2-1, T-S-F5-U08-1-2, T-S-F5-U08-2-2, T-S-F5-U08-3-2, T-S-F5-U02-1-1, T-S-F5-U01-3-1, T-S-F5-U01-2-1, T-S-F5-U01-1-1]

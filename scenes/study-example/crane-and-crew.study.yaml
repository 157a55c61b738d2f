# An example study (docs/studies.md): a one-story building of two units, its tower crane hired at
# one of two hourly rates, an erection crew of 3 or 6, and the crew's connecting taking 3 or 5
# minutes a piece: 8 variants, a few seconds on one core.
study: crane-and-crew
description: What the crane costs an hour, how large the erection crew is, and how long connecting takes.
base: building.plan.yaml
axes:
  - path: agents.crane-1.hourly_cost
    name: crane_rate
    values: [22000, 25000]
  - path: agents.crew-a.crew
    name: crew
    values: [3, 6]
  - path: tasks.*.connect
    name: connect
    values: [3 min, 5 min]
collect: [makespan, cost, rejected, waits, utilisation, totals.cost_by_agent.crane-1]

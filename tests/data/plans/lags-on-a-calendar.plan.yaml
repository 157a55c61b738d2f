# Crew work on a working calendar with both kinds of lag (docs/schedules.md, "Lags in working
# time"): the grout after the pour waits 2 h of working time (from Friday 16:30: half an hour on
# Friday, 08:00 to 09:30 on Monday); the strike after the grout 48 h of elapsed time, curing
# through two nights (from Monday 10:30 to Wednesday 10:30). tests/schemas/schema_test.py checks
# the plan and its report against their schemas.
plan: lags on a calendar
calendar:
  start: 2027-04-30T16:00
  time_zone: Europe/Paris
site: {ground: {size: [20, 20]}}
components: {}
agents:
  crew-a: {crew: 2, hourly_cost: 1000}
tasks:
  - {id: pour, crew: crew-a, duration: 30 min}
  - {id: grout, crew: crew-a, duration: 1 h, after: [{task: pour, lag: 2 h}]}
  - {id: strike, crew: crew-a, duration: 1 h, after: [{task: grout, elapsed_lag: 48 h}]}

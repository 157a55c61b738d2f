# A delivery area without its height.
delivery: {x: 1, y: 2}

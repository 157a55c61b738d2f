robot: â‚ broken

# Syntax: a plain string, not a mapping of keys.
just some words

# Placeholder design file for the config loader tests, which only check that it exists.
cages: []

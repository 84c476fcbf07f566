# expect: the scene must be a map
# One mistake: the document is a list.
- robot
- ring

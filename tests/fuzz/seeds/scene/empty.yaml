# expect: the scene file is empty
# One mistake: no keys at all.

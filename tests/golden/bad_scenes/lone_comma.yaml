# expect: YAML syntax error: unexpected text
# One mistake: a lone comma at the top level (yaml-cpp 0.7 LoadAll loops forever on it).
,

# `cmake --graphviz=layers.dot build` draws the project's own targets only (the core layers,
# the shell, the tests), not the system libraries.
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
set(GRAPHVIZ_IGNORE_TARGETS "GTest::.*;gtest.*;gmock.*;benchmark.*;.*_bench;.*_test;.*_tests;.*fuzz.*")

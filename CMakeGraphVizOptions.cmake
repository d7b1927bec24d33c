# `cmake --graphviz` (scripts/architecture-graph.sh): the layers and the CLI, not the tests,
# benchmarks or external libraries.
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
set(GRAPHVIZ_IGNORE_TARGETS ".*_test" ".*_bench" ".*_fuzz")

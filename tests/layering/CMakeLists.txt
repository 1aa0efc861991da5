# The layer table of docs/design.md holds: no folder links or includes one above it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py")
add_test(NAME Layering.NoFolderUsesOneAboveIt
         COMMAND Python3::Interpreter "${check}" --design "${PROJECT_SOURCE_DIR}/docs/design.md"
                 --graph "${PROJECT_BINARY_DIR}/evocpg_link_graph.txt"
                 --source-root "${PROJECT_SOURCE_DIR}")
# The check fails, naming both ends, on a graph where a layer links one above it.
add_test(NAME Layering.AnUpwardLinkIsNamed
         COMMAND Python3::Interpreter "${check}" --design "${PROJECT_SOURCE_DIR}/docs/design.md"
                 --graph "${CMAKE_CURRENT_SOURCE_DIR}/upward_link.txt"
                 --source-root "${PROJECT_SOURCE_DIR}")
set_tests_properties(Layering.NoFolderUsesOneAboveIt PROPERTIES LABELS unit)
set_tests_properties(Layering.AnUpwardLinkIsNamed PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "evocpg_qea \\(optimisers\\) links evocpg_experiments \\(the program\\)")

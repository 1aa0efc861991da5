# tests of experiments/: the command line (cli/), the optimiser comparison (compare/) and the
# paper's experiments (paper/)
add_subdirectory(cli)
add_subdirectory(compare)
add_subdirectory(paper)

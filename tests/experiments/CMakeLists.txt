# tests of experiments/: the command line (cli/) and the optimiser comparison (compare/)
add_subdirectory(cli)
add_subdirectory(compare)

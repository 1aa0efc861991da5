# tests of core/, one folder per library of it
add_subdirectory(config)
add_subdirectory(data)
add_subdirectory(eval)
add_subdirectory(json)
add_subdirectory(optimize)
add_subdirectory(store)
add_subdirectory(dds)

add_subdirectory(linear_gp)
add_subdirectory(random_search)
add_subdirectory(sbb)
add_subdirectory(neat)

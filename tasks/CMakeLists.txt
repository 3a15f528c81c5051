add_subdirectory(acrobot)
add_subdirectory(xor)

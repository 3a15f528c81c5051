add_subdirectory(acrobot)
add_subdirectory(xor)
add_subdirectory(double_pole)

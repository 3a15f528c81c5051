add_subdirectory(acrobot)

neuroevo_add_builtin(neuroevo_algorithm_random_search SOURCES
  linear_policy.cpp
  random_search.cpp
)
